// The soak run's short version (npm run soak is the long one, 200,000 steps): 20,000 fixed steps of
// the game world played by the driver after 20,000 of warm-up, levels cleared and rebuilt, games
// lost and begun again, with the live entity count, the heap and the ArrayBuffers after GC flat.
// And the soak's own checks, shown to fail: a world kept alive after its level ended, or a level
// built with one entity more than the last time, is reported.

import { describe, expect, it } from 'vitest';
import { createNamedEntity } from '../../src/ecs/entities';
import type { GhostlightWorld } from '../../src/ecs/world';
import { GhostlightInputError } from '../../src/core/errors';
import { formatSoakReport, runSoak, soakProblems, SOAK_BUFFER_GROWTH_LIMIT, SOAK_HEAP_GROWTH_LIMIT } from '../support/soak';

/**
 * V8 is still compiling and optimising the systems for the first tens of thousands of steps, and
 * what it adds shows as heap growth (1.1 to 1.3 MB over the first 100,000 steps measured from a
 * cold start); a warm-up as long as the frame-allocation test's takes most of that away.
 */
const WARM_UP_STEPS = 20_000;
const SHORT_STEPS = 20_000;

describe('the soak run (short version)', () => {
  it('plays 20,000 steps through cleared levels and lost games with the entity count and the heap flat', async () => {
    const report = await runSoak({ steps: SHORT_STEPS, warmUpSteps: WARM_UP_STEPS, seed: 1, sampleEvery: 5_000 });
    console.log(formatSoakReport(report));

    expect(soakProblems(report), formatSoakReport(report)).toEqual([]);
    // It played: pellets eaten (their entities removed), lives lost, levels cleared and built anew,
    // and the game begun again after a game over.
    expect(report.pelletsEaten).toBeGreaterThan(300);
    expect(report.livesLost).toBeGreaterThan(0);
    expect(report.levelsCompleted).toBeGreaterThan(0);
    expect(report.restarts).toBeGreaterThan(0);
    expect(report.levelStartCounts[0]).toBeGreaterThan(2);
    expect(report.levelStartEntities[1]).not.toBeNull();
    // Flat: the same count at every start of a level, each sample's count what the start less the
    // eaten leaves, and the heap back within the bound.
    expect(report.entityMismatches).toEqual([]);
    for (const sample of report.samples) expect(sample.entities).toBe(sample.expectedEntities);
    expect(report.entitiesEnd).toBe(report.entitiesStart);
    expect(report.heapEnd - report.heapStart).toBeLessThan(SOAK_HEAP_GROWTH_LIMIT);
    expect(report.buffersEnd - report.buffersStart).toBeLessThan(SOAK_BUFFER_GROWTH_LIMIT);
  }, 120_000);

  it('reports the heap growing when each level\'s world is kept alive after the next replaced it', async () => {
    const kept: GhostlightWorld[] = [];
    const report = await runSoak({
      steps: SHORT_STEPS, warmUpSteps: 5_000, seed: 2, sampleEvery: SHORT_STEPS, onLevelStart: (world) => kept.push(world),
    });
    const measuredStarts = report.levelStarts;
    expect(measuredStarts).toBeGreaterThan(2);
    expect(kept.length).toBeGreaterThan(measuredStarts);
    console.log(`with every level's world kept: ${formatSoakReport(report)}`);
    expect(report.heapEnd - report.heapStart).toBeGreaterThan(SOAK_HEAP_GROWTH_LIMIT);
    expect(report.buffersEnd - report.buffersStart).toBeGreaterThan(SOAK_BUFFER_GROWTH_LIMIT);
    const problems = soakProblems(report).join('\n');
    expect(problems).toMatch(/heap after GC grew by \d+ bytes/);
    expect(problems).toMatch(/ArrayBuffers after GC grew by \d+ bytes/);
  }, 120_000);

  it('reports a level that starts with more entities than it did the first time', async () => {
    let levelOneStarts = 0;
    const report = await runSoak({
      steps: SHORT_STEPS, warmUpSteps: 0, seed: 3, sampleEvery: SHORT_STEPS,
      // From its second start on, level 1 has a stray entity, as a spawn leaked into each new world would add.
      onLevelStart: (world, levelIndex) => {
        if (levelIndex === 0 && levelOneStarts++ > 0) createNamedEntity(world, 'stray');
      },
    });
    const first = report.levelStartEntities[0]!;
    expect(levelOneStarts).toBeGreaterThan(2);
    expect(soakProblems(report)).toContain(`level 1 started with ${first + 1} entities at step 0; its first start had ${first}`);
  }, 120_000);

  it('refuses a number of steps, a warm-up, a seed or a sampling interval that is not a whole number', async () => {
    await expect(runSoak({ steps: 0, warmUpSteps: 0, seed: 1, sampleEvery: 1 })).rejects.toThrow(GhostlightInputError);
    await expect(runSoak({ steps: 1.5, warmUpSteps: 0, seed: 1, sampleEvery: 1 })).rejects.toThrow('runSoak: steps is 1.5; expected a whole number >= 1');
    await expect(runSoak({ steps: 10, warmUpSteps: -1, seed: 1, sampleEvery: 1 })).rejects.toThrow('warmUpSteps is -1');
    await expect(runSoak({ steps: 10, warmUpSteps: 0, seed: Number.NaN, sampleEvery: 1 })).rejects.toThrow('seed is NaN');
    await expect(runSoak({ steps: 10, warmUpSteps: 0, seed: 1, sampleEvery: 0 })).rejects.toThrow('sampleEvery is 0');
    await expect(runSoak({ steps: 10, warmUpSteps: 0, seed: 1, sampleEvery: 1, levels: [] })).rejects.toThrow('levels is empty');
  });
});
