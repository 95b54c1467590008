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

export interface InterleavedAll {
  rounds: number;
  framesPerRound: number;
  /** Per side, every frame's time. */
  times: number[][];
  /** Per side, per round: the median of its frames in that round. */
  roundMedians: number[][];
  seconds: number;
}

/**
 * Any number of sides timed in rounds: each round runs `framesPerRound` frames of every side in
 * turn, the order rotated by one every round, so that no side always runs first or after the same
 * neighbour. interleave() is the two-sided case.
 */
export async function interleaveAll(sides: readonly ((frames: number) => Promise<number[]>)[], options: InterleaveOptions): Promise<InterleavedAll> {
  const { rounds, framesPerRound, maxSeconds = Infinity, minRounds = 3 } = options;
  const start = Date.now();
  const result: InterleavedAll = { rounds: 0, framesPerRound, times: sides.map(() => []), roundMedians: sides.map(() => []), seconds: 0 };
  for (let round = 0; round < rounds; round++) {
    for (let turn = 0; turn < sides.length; turn++) {
      const side = (round + turn) % sides.length;
      const times = await sides[side]!(framesPerRound);
      result.times[side]!.push(...times);
      result.roundMedians[side]!.push(median(times));
    }
    result.rounds = round + 1;
    result.seconds = (Date.now() - start) / 1000;
    if (result.seconds > maxSeconds && result.rounds >= minRounds) break;
  }
  return result;
}

/** Per round, side a's median over side b's (NaN where either did not run). */
export function roundRatios(all: InterleavedAll, a: number, b: number): number[] {
  return all.roundMedians[a]!.map((value, round) => value / all.roundMedians[b]![round]!);
}
