// Validates a glTF 2.0 file (.glb or .gltf) with the Khronos glTF-Validator, the reference checker
// that engines and Blender's importer follow. The npm package is a library without a command line:
// this is that command line.
//
//   node tools/consumers/validate_gltf.mjs FILE.glb
//
// Prints the issue counts, then every message (errors and warnings, infos and hints too, so that a
// failing test shows everything at once). Exit code: 0 valid (warnings allowed), 1 errors found,
// 2 bad usage or a file the validator could not read at all.
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import validator from 'gltf-validator';

const kSeverityNames = ['error', 'warning', 'info', 'hint'];

async function Main(args) {
  if (args.length !== 1) {
    console.error('usage: node validate_gltf.mjs FILE.glb');
    return 2;
  }
  const file = args[0];
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (error) {
    console.error(`${file}: ${error.message}`);
    return 2;
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: basename(file),
      maxIssues: 0,  // unlimited: a test wants to see all of them
      writeTimestamp: false,
    });
  } catch (error) {
    // A rejected promise: the format could not even be detected.
    console.error(`${file}: the validator could not read it: ${error}`);
    return 2;
  }
  const issues = report.issues;
  console.log(`${file}: glTF-Validator ${report.validatorVersion}: ${issues.numErrors} errors, ` +
              `${issues.numWarnings} warnings, ${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    const severity = kSeverityNames[m.severity] ?? `severity ${m.severity}`;
    const where = m.pointer ?? (m.offset !== undefined ? `byte ${m.offset}` : '');
    console.log(`  ${severity} ${m.code} ${where}: ${m.message}`);
  }
  return issues.numErrors > 0 ? 1 : 0;
}

process.exitCode = await Main(process.argv.slice(2));
