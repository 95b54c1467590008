// The head-to-head's workloads (canvas size and object count, 8 lights), which the benchmarks that
// explain its figures (bench/overdraw.bench.ts) measure too.

export const HEAD_TO_HEAD_WORKLOADS: readonly { width: number; height: number; objects: number }[] = [
  { width: 640, height: 480, objects: 100 },
  { width: 640, height: 480, objects: 1_000 },
  { width: 640, height: 480, objects: 5_000 },
  { width: 128, height: 128, objects: 1_000 },
  { width: 128, height: 128, objects: 5_000 },
];
