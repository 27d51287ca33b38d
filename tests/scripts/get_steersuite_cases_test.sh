#!/usr/bin/env bash
# scripts/get_steersuite_cases.sh --from: a copy is verified file by file against
# scripts/steersuite/SHA256SUMS, a copy with one file changed or missing is refused and writes
# nothing, and an earlier good folder is left as it was. Needs the cases (TAUWALK_STEERSUITE_DIR);
# exits 77 (skipped) without them.
set -uo pipefail

root_dir="$1"
cases="${TAUWALK_STEERSUITE_DIR:-$2}"
script="${root_dir}/scripts/get_steersuite_cases.sh"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

# Whatever the cases, a source without them is refused.
mkdir -p "${work}/empty"
"${script}" --from "${work}/empty" "${work}/none" >"${work}/log" 2>&1 && fail "an empty source was accepted"
[[ ! -e "${work}/none" ]] || fail "a refused copy left ${work}/none"
grep -q "missing from" "${work}/log" || fail "the refusal does not name the missing files: $(cat "${work}/log")"
echo "ok: a source without the cases is refused, nothing written"

if [[ ! -f "${cases}/TestCaseSchema.xsd" ]]; then
  echo "SKIP: no SteerSuite cases at ${cases}: get them with scripts/get_steersuite_cases.sh DIR and set TAUWALK_STEERSUITE_DIR=DIR"
  exit 77
fi

"${script}" --from "${cases}" "${work}/good" >"${work}/log" 2>&1 || fail "copy failed: $(cat "${work}/log")"
[[ "$(find "${work}/good" -type f | wc -l)" -eq "$(($(wc -l <"${root_dir}/scripts/steersuite/SHA256SUMS") + 1))" ]] ||
  fail "the copy does not hold the manifest's files and INDEX.txt"
echo "ok: a copy of the cases is verified and put in place"

"${script}" --from "${cases}" "${work}/good" >"${work}/log" 2>&1 || fail "second copy failed"
grep -q "already holds" "${work}/log" || fail "a verified folder was copied again: $(cat "${work}/log")"
echo "ok: a folder that already verifies is left alone"

cp -r "${cases}" "${work}/tampered"
echo " " >>"${work}/tampered/simple-1.xml"
rm -f "${work}/good/INDEX.txt"  # no longer verifies, so the script tries to replace it
before="$(cd "${work}/good" && find . -type f | sort | xargs sha256sum)"
"${script}" --from "${work}/tampered" "${work}/good" >"${work}/log" 2>&1 && fail "a changed case was accepted"
grep -q "simple-1.xml: SHA-256" "${work}/log" || fail "the refusal does not name the changed file: $(cat "${work}/log")"
[[ "$(cd "${work}/good" && find . -type f | sort | xargs sha256sum)" == "${before}" ]] ||
  fail "a refused copy changed the earlier folder"
echo "ok: a changed case is refused by name and the earlier folder kept"

mkdir -p "${work}/other" && echo "mine" >"${work}/other/notes.txt"
"${script}" --from "${cases}" "${work}/other" >"${work}/log" 2>&1 && fail "a folder of other files was replaced"
[[ -f "${work}/other/notes.txt" ]] || fail "a folder of other files lost them"
echo "ok: a folder holding other files is not replaced"
