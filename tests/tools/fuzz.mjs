#!/usr/bin/env node
// A long run of the UI fuzzer (tests/browser/robust.test.ts):
//   npm run fuzz -- --actions 5000 --seed 20261215
// --actions defaults to 1,000 and --seed to today's (UTC YYYYMMDD), as in `npm test`;
// --seed random picks one (it is printed). Only the fuzzer runs, in the browser project.
import { spawnSync } from 'node:child_process';
import { parseArgs } from 'node:util';

const { values } = parseArgs({ options: { actions: { type: 'string' }, seed: { type: 'string' } } });
const env = { ...process.env };
if (values.actions !== undefined) env.FUZZ_ACTIONS = values.actions;
if (values.seed !== undefined) env.FUZZ_SEED = values.seed;
const args = ['vitest', 'run', '--project', 'browser', 'tests/browser/robust.test.ts', '-t', 'UI fuzzer'];
const r = spawnSync('npx', args, { stdio: 'inherit', env });
process.exit(r.status ?? 1);
