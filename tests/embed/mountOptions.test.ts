// The embedding API's option checks and level resolution (no browser needed): what each option
// accepts, the exact message for what it does not, and that the bundled levels compiled into the
// library are the files in public/levels/.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BUNDLED_LEVELS } from '../../src/maze/bundledLevels';
import { BUNDLED_LEVEL_TEXTS } from '../../src/maze/bundledLevelTexts';
import { checkMountOptions, resolveLevels } from '../../src/embed/options';
import { mount } from '../../src/embed/mount';
import { GhostlightInputError } from '../../src/core/errors';

describe('BUNDLED_LEVEL_TEXTS', () => {
  it('holds exactly the bundled level files, as they are on disk', () => {
    expect(Object.keys(BUNDLED_LEVEL_TEXTS)).toEqual(BUNDLED_LEVELS.map((level) => level.file));
    for (const { file } of BUNDLED_LEVELS) {
      expect(BUNDLED_LEVEL_TEXTS[file]).toBe(readFileSync(new URL(`../../public/${file}`, import.meta.url), 'utf8'));
    }
  });
});

describe('resolveLevels', () => {
  const files = BUNDLED_LEVELS.map((level) => level.file);

  it('plays every bundled level by default, from their compiled-in text', () => {
    const { levels, startLevel } = resolveLevels(undefined);
    expect(startLevel).toBe(0);
    expect(levels.map((level) => level.file)).toEqual(files);
    expect(levels.every((level) => level.text === BUNDLED_LEVEL_TEXTS[level.file])).toBe(true);
  });

  it('starts at a bundled level by name, keeping the ones after it', () => {
    expect(resolveLevels('level2').startLevel).toBe(1);
    expect(resolveLevels('level3').levels.map((level) => level.file)).toEqual(files);
  });

  it('takes text with a line break as a level of its own, and anything else as a URL', () => {
    expect(resolveLevels('###\n#P#')).toEqual({ levels: [{ file: 'inline level', text: '###\n#P#' }], startLevel: 0 });
    expect(resolveLevels('https://example.com/maze.txt')).toEqual({ levels: [{ file: 'https://example.com/maze.txt', url: 'https://example.com/maze.txt' }], startLevel: 0 });
    expect(resolveLevels('mazes/a.txt').levels).toEqual([{ file: 'mazes/a.txt', url: 'mazes/a.txt' }]);
  });

  it.each([
    ['level9', 'mount options: level is "level9"; expected a bundled level\'s name: level1, level2, level3'],
    ['', 'mount options: level is ""; expected a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text'],
    [42, 'mount options: level is 42; expected a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text'],
  ])('refuses %j', (level, message) => {
    expect(() => resolveLevels(level as string)).toThrow(message);
  });
});

describe('checkMountOptions', () => {
  it('accepts every option at its documented values, and no options at all', () => {
    expect(checkMountOptions(undefined)).toEqual({});
    const all = {
      level: 'level1', seed: 4294967295, quality: 'low', muted: true, controls: false, maxPixelRatio: 1,
      deterministic: true, fixedStep: 0.02, size: { width: 10, height: 10 }, skipTitle: true, storage: null,
    };
    expect(checkMountOptions(all)).toEqual(all);
  });

  it.each([
    [null, 'mount options: is null; expected an object such as { level: \'level1\' }'],
    [[], 'mount options: is []; expected an object such as { level: \'level1\' }'],
    [{ seed: 'abc' }, 'mount options: seed is "abc"; expected a whole number from 0 to 4294967295'],
    [{ seed: -1 }, 'mount options: seed is -1; expected a whole number from 0 to 4294967295'],
    [{ seed: 1.5 }, 'mount options: seed is 1.5; expected a whole number from 0 to 4294967295'],
    [{ seed: Number.NaN }, 'mount options: seed is NaN; expected a whole number from 0 to 4294967295'],
    [{ quality: 'ultra' }, 'mount options: quality is "ultra"; expected one of low, medium, high'],
    [{ controls: 'off' }, 'mount options: controls is "off"; expected true or false'],
    [{ deterministic: 1 }, 'mount options: deterministic is 1; expected true or false'],
    [{ levels: ['a'] }, 'mount options: unknown option "levels"; expected one of level, seed, quality, muted, controls, maxPixelRatio, deterministic, fixedStep, size, skipTitle, reduceFlashing, autofocus, label, loading, storage'],
  ])('refuses %j', (options, message) => {
    expect(() => checkMountOptions(options)).toThrow(message);
  });
});

describe('mount() given no element (here in Node, where there is no DOM at all)', () => {
  it('returns a handle, then rejects ready and fires error naming what it got; it never throws at the page', async () => {
    for (const [container, shown] of [
      [{}, '[object Object]'],
      [null, 'null'],
      ['#game', '"#game"'],
      [Object.create(null), '[object Object]'],
    ] as const) {
      const game = mount(container as unknown as HTMLElement, { seed: 1 });
      const events: string[] = [];
      game.on('error', ({ message }) => events.push(message));
      const message = `mount: container is ${shown}; expected an HTML element to draw into`;
      await expect(game.ready).rejects.toThrow(new GhostlightInputError(message));
      expect(events).toEqual([message]);
      game.destroy();
    }
  });

  it('on() and off() refuse an event a game does not fire, or a listener that is not a function', async () => {
    const game = mount({} as HTMLElement);
    await game.ready.catch(() => {});
    const types = 'expected one of score, life-lost, level-complete, game-over, context-lost, context-restored, entity-isolated, ready, visibility, error';
    expect(() => game.on('scroe' as 'score', () => {})).toThrow(new GhostlightInputError(`on: event type "scroe" is not one a game fires; ${types}`));
    expect(() => game.off(42 as unknown as 'score', () => {})).toThrow(new GhostlightInputError(`off: event type 42 is not one a game fires; ${types}`));
    expect(() => game.on('score', undefined as unknown as () => void)).toThrow(new GhostlightInputError('on: listener is undefined; expected a function'));
    expect(() => game.on('score', {} as unknown as () => void)).toThrow(new GhostlightInputError('on: listener is an object; expected a function'));
    const off = game.on('score', () => {});
    expect(typeof off).toBe('function');
    off();
  });
});
