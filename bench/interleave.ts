// Two sides of one comparison timed in rounds, alternately, so that a slow spell of this shared
// machine falls on both alike (as headToHead.bench.ts does): each round runs `framesPerRound`
// frames of one side, then of the other, the order swapped every round so that neither always
// runs first. The ratio of each round's medians (a / b) is kept as well as the times.

/** The ⌊n/2⌋-th of the sorted values (the upper median), as the other benchmarks take it. */
export const median = (values: readonly number[]): number => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

export interface TimeSummary {
  median: number;
  worst: number;
  frames: number;
}

export function summarise(times: readonly number[]): TimeSummary {
  return { median: median(times), worst: Math.max(...times), frames: times.length };
}

/** A whole number from the environment (at least `min`), or the default; anything else is an error naming the variable. */
export function envInteger(name: string, fallback: number, min = 1): number {
  const raw = process.env[name];
  if (raw === undefined || raw.trim() === '') return fallback;
  const value = Number(raw);
  if (!Number.isInteger(value) || value < min) throw new Error(`${name} is "${raw}"; expected a whole number >= ${min}`);
  return value;
}

export interface InterleaveOptions {
  rounds: number;
  framesPerRound: number;
  /**
   * Stop after the round that takes the comparison past this many seconds, once `minRounds` are
   * done, so that one slow point cannot hold up a whole run; default no limit.
   */
  maxSeconds?: number;
  minRounds?: number;
}

export interface Interleaved {
  /** Rounds actually run (fewer than asked when maxSeconds stopped it). */
  rounds: number;
  framesPerRound: number;
  a: number[];
  b: number[];
  /** Per round: the median of a's frames over the median of b's. */
  ratios: number[];
  seconds: number;
}

/** `run(frames)` times that many frames of one side and returns one time (ms) per frame. */
export async function interleave(
  a: (frames: number) => Promise<number[]>,
  b: (frames: number) => Promise<number[]>,
  options: InterleaveOptions,
): Promise<Interleaved> {
  const { rounds, framesPerRound, maxSeconds = Infinity, minRounds = 3 } = options;
  const start = Date.now();
  const result: Interleaved = { rounds: 0, framesPerRound, a: [], b: [], ratios: [], seconds: 0 };
  for (let round = 0; round < rounds; round++) {
    let timesA: number[];
    let timesB: number[];
    if (round % 2 === 0) {
      timesA = await a(framesPerRound);
      timesB = await b(framesPerRound);
    } else {
      timesB = await b(framesPerRound);
      timesA = await a(framesPerRound);
    }
    result.a.push(...timesA);
    result.b.push(...timesB);
    result.ratios.push(median(timesA) / median(timesB));
    result.rounds = round + 1;
    result.seconds = (Date.now() - start) / 1000;
    if (result.seconds > maxSeconds && result.rounds >= minRounds) break;
  }
  return result;
}

/** The ratios' median and range, as "1.02 (0.95 to 1.10)". */
export function ratioText(ratios: readonly number[]): string {
  if (ratios.length === 0) return '–';
  return `${median(ratios).toFixed(2)} (${Math.min(...ratios).toFixed(2)} to ${Math.max(...ratios).toFixed(2)})`;
}
