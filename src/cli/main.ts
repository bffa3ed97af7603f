#!/usr/bin/env node
import { writeFileSync } from 'node:fs';
import { argv, exit, stderr, stdout } from 'node:process';
import { fixtures } from '../model/exercise/fixtures.ts';
import { testFileSource } from '../model/exercise/test-file.ts';
import { parseArgs, USAGE } from './args.ts';

// The package's bin (package.json "bin"): argv in, a file or standard output out; the work is the model's.
const parsed = parseArgs(argv.slice(2));
if (!parsed.ok) {
  stderr.write(`spline-lookup: ${parsed.message}\n\n${USAGE}`);
  exit(2);
}
const { command } = parsed;
if (command.command === 'help') {
  stdout.write(USAGE);
} else if (command.command === 'fixtures') {
  stdout.write(JSON.stringify(fixtures(command.seed, command.count, command.level), null, 2) + '\n');
} else {
  const source = testFileSource(fixtures(command.seed, command.count, command.level), command.importPath);
  if (command.out) {
    writeFileSync(command.out, source);
    stderr.write(`spline-lookup: wrote ${command.out} (${command.count} cases)\n`);
  } else stdout.write(source);
}
