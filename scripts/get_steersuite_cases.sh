#!/usr/bin/env bash
# Puts SteerSuite's public test cases into DIR, for the tests that run them (README.md, "Tests that
# need files from outside the tree"); then `TAUWALK_STEERSUITE_DIR=DIR` makes the tests use them.
#
#   scripts/get_steersuite_cases.sh DIR              fetch from SteerSuite's GitHub repository
#   scripts/get_steersuite_cases.sh --from SRC DIR   copy from a local copy of the cases (SRC)
#
# The cases are SteerSuite's data (Singh, Kapadia, Faloutsos, Reinman, Berseth; GPLv3), not part of
# tauwalk: they are fetched, never committed. The fetch is pinned to one commit of
# https://github.com/SteerSuite/Release (its testcases/ folder), and every file, fetched or copied,
# must match its SHA-256 in scripts/steersuite/SHA256SUMS: 100 cases and TestCaseSchema.xsd.
# INDEX.txt (one line a case: agents, obstacles, world size; written for tauwalk's tests) comes
# from scripts/steersuite/. The files go to a temporary folder beside DIR, which replaces DIR only
# when every file is verified; a DIR that already verifies is left alone. Needs curl (fetching)
# and sha256sum.
set -euo pipefail

readonly kRepository="SteerSuite/Release"
readonly kCommit="8bb5a68c0a115f90a98fd7eba4b2997e30aabcee"
readonly kFolder="testcases"

root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
manifest="${root_dir}/scripts/steersuite/SHA256SUMS"
index="${root_dir}/scripts/steersuite/INDEX.txt"

usage() {
  echo "usage: $0 [--from SRC] DIR" >&2
  exit 2
}

from=""
dir=""
while (($#)); do
  case "$1" in
    --from)
      (($# >= 2)) || usage
      from="$2"
      shift 2
      ;;
    -h | --help) usage ;;
    -*) usage ;;
    *)
      [[ -z "${dir}" ]] || usage
      dir="$1"
      shift
      ;;
  esac
done
[[ -n "${dir}" ]] || usage
if [[ -n "${from}" && ! -d "${from}" ]]; then
  echo "get_steersuite_cases: no folder ${from}" >&2
  exit 2
fi
command -v sha256sum >/dev/null || { echo "get_steersuite_cases: sha256sum is missing" >&2; exit 1; }

# Every file of the manifest present in `$1` with its hash (and INDEX.txt as in the tree).
verified() {
  [[ -d "$1" ]] && (cd "$1" && sha256sum --check --quiet --strict "${manifest}" >/dev/null 2>&1) &&
    cmp -s "${index}" "$1/INDEX.txt"
}

if verified "${dir}"; then
  echo "get_steersuite_cases: ${dir} already holds the $(wc -l <"${manifest}") files, verified"
  exit 0
fi

# Only an earlier folder of cases is replaced, never a folder that holds anything else.
if [[ -e "${dir}" && ! ( -d "${dir}" && ( -z "$(ls -A "${dir}")" || -f "${dir}/TestCaseSchema.xsd" ) ) ]]; then
  echo "get_steersuite_cases: ${dir} exists and is not a folder of SteerSuite's cases: not replaced" >&2
  exit 2
fi

if [[ -z "${from}" ]]; then
  command -v curl >/dev/null || { echo "get_steersuite_cases: curl is missing" >&2; exit 1; }
fi

parent="$(dirname "${dir}")"
mkdir -p "${parent}"
work="$(mktemp -d "${parent}/.steersuite.XXXXXX")"
trap 'rm -rf "${work}"' EXIT

source_name="${from:-https://raw.githubusercontent.com/${kRepository}/${kCommit}/${kFolder}}"
echo "get_steersuite_cases: $(wc -l <"${manifest}") files from ${source_name}"
failed=0
while read -r hash name; do
  [[ -n "${name}" ]] || continue
  mkdir -p "${work}/$(dirname "${name}")"
  if [[ -n "${from}" ]]; then
    if [[ ! -f "${from}/${name}" ]]; then
      echo "get_steersuite_cases: missing from ${from}: ${name}" >&2
      failed=1
      continue
    fi
    cp "${from}/${name}" "${work}/${name}"
  elif ! curl -fsSL --retry 3 -o "${work}/${name}" "${source_name}/${name}"; then
    echo "get_steersuite_cases: could not fetch ${source_name}/${name} (no network? --from SRC copies" \
      "from a local copy instead)" >&2
    failed=1
    break
  fi
  actual="$(sha256sum "${work}/${name}" | cut -d' ' -f1)"
  if [[ "${actual}" != "${hash}" ]]; then
    echo "get_steersuite_cases: ${name}: SHA-256 ${actual}, expected ${hash}" >&2
    failed=1
  fi
done <"${manifest}"
if ((failed)); then
  echo "get_steersuite_cases: nothing written to ${dir}" >&2
  exit 1
fi
cp "${index}" "${work}/INDEX.txt"

# Into place: an earlier DIR is replaced only now, when everything is verified.
if [[ -e "${dir}" ]]; then
  old="${work}.old"
  mv "${dir}" "${old}"
  mv "${work}" "${dir}"
  rm -rf "${old}"
else
  mv "${work}" "${dir}"
fi
trap - EXIT
echo "get_steersuite_cases: ${dir} verified; run the tests with TAUWALK_STEERSUITE_DIR=$(cd "${dir}" && pwd)"
