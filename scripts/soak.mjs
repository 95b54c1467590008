// `npm run soak`: the soak run (tests/support/soak.ts) for 200,000 fixed steps of the game world,
// about 56 minutes of play, printing its figures, and exiting non-zero when the entity counts or
// the heap are not flat. The module is TypeScript, so it is loaded through Vite's module runner
// (the same transform vitest uses), which needs no added dependency.
//
//   npm run soak                              200,000 steps after 20,000 of warm-up, seed 1
//   npm run soak -- --steps=50000 --seed=7    or GHOSTLIGHT_SOAK_STEPS, _WARM_UP, _SEED, _SAMPLE_EVERY
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const SETTINGS = [
  // [argument, environment variable, default]
  ['steps', 'GHOSTLIGHT_SOAK_STEPS', 200_000],
  ['warm-up', 'GHOSTLIGHT_SOAK_WARM_UP', 20_000],
  ['seed', 'GHOSTLIGHT_SOAK_SEED', 1],
  ['sample-every', 'GHOSTLIGHT_SOAK_SAMPLE_EVERY', 20_000],
];

function settings(argv, env) {
  const values = {};
  const known = new Set(SETTINGS.map(([name]) => name));
  for (const argument of argv) {
    const match = /^--([a-z-]+)=(.*)$/.exec(argument);
    if (!match || !known.has(match[1])) {
      throw new Error(`soak: unknown argument "${argument}"; expected ${SETTINGS.map(([name]) => `--${name}=N`).join(', ')}`);
    }
    values[match[1]] = [match[2], argument];
  }
  const result = {};
  for (const [name, variable, fallback] of SETTINGS) {
    const [text, where] = values[name] ?? (env[variable] !== undefined ? [env[variable], `${variable}=${env[variable]}`] : [String(fallback), 'default']);
    const number = Number(text);
    if (!(text.trim() !== '' && Number.isInteger(number) && number >= 0)) {
      throw new Error(`soak: ${where} is not a whole number >= 0`);
    }
    result[name] = number;
  }
  return result;
}

let options;
try {
  options = settings(process.argv.slice(2), process.env);
} catch (error) {
  console.error(error.message);
  process.exit(2);
}

const { module: soak } = await runnerImport(fileURLToPath(new URL('../tests/support/soak.ts', import.meta.url)));
console.log(`soak: ${options.steps} steps after ${options['warm-up']} of warm-up, seed ${options.seed}, a sample every ${options['sample-every']} steps`);
let report;
try {
  report = await soak.runSoak({
    steps: options.steps,
    warmUpSteps: options['warm-up'],
    seed: options.seed,
    sampleEvery: options['sample-every'],
    onSample: (sample) => console.log(soak.formatSoakSample(sample)),
  });
} catch (error) {
  // A refused option is the caller's to fix: its message says what and what is expected.
  if (error?.name !== 'GhostlightInputError') throw error;
  console.error(error.message);
  process.exit(2);
}
console.log(soak.formatSoakReport(report));
const problems = soak.soakProblems(report);
if (problems.length > 0) {
  console.error(`soak: NOT FLAT\n${problems.map((problem) => `  ${problem}`).join('\n')}`);
  process.exit(1);
}
console.log('soak: flat');
