// Holds src/maze/level.ts (the level file parser) to the format in public/levels/README.md: the
// bundled levels parse and grow harder, every bad file is refused with its exact message and
// position, and no input makes it throw anything but a LevelError.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BUNDLED_LEVELS } from '../../src/maze/bundledLevels';
import { DEFAULT_LEVEL_SETTINGS, LevelError, MAX_GHOSTS, MAX_LEVEL_FILE_BYTES, MAX_LEVEL_SIDE, MIN_LEVEL_SIDE, PLAYER_LIGHT_COUNT, parseLevel, type Level } from '../../src/maze/level';
import { isWalkable, tileAt } from '../../src/maze/level';
import { MAX_LIGHT_COUNT } from '../../src/lighting/limits';
import { GhostlightInputError } from '../../src/core/errors';

const PUBLIC = fileURLToPath(new URL('../../public/', import.meta.url));
const FILE = 'levels/bad.txt';

function readBundled(file: string): string {
  return readFileSync(PUBLIC + file, 'utf8');
}

/** Parses text, expects a LevelError, returns it. */
function errorOf(text: string, file = FILE): LevelError {
  try {
    parseLevel(text, file);
  } catch (error) {
    expect(error).toBeInstanceOf(LevelError);
    return error as LevelError;
  }
  throw new Error('expected a LevelError, but the level parsed');
}

/** The error's message, after checking that its line and column are the ones the message starts with. */
function messageOf(text: string, file = FILE): string {
  const error = errorOf(text, file);
  expect(error.message.startsWith(`${error.file}:${error.line}:${error.column}: `)).toBe(true);
  return error.message;
}

const lines = (...rows: string[]): string => rows.join('\n');

/** The smallest playable level: a player, one pellet, one ghost. */
const SMALLEST = lines('#####', '#P.G#', '#####');

describe('the bundled levels', () => {
  const parsed = BUNDLED_LEVELS.map(({ file }) => parseLevel(readBundled(file), file));

  it('are level1 to level3, in play order', () => {
    expect(BUNDLED_LEVELS.map((level) => level.file)).toEqual(['levels/level1.txt', 'levels/level2.txt', 'levels/level3.txt']);
  });

  it('parse, with the sizes, ghosts and lamps each was designed with', () => {
    expect(parsed.map((level) => [level.width, level.height, level.ghostStarts.length, level.lamps.length])).toEqual([
      [19, 17, 4, 2],
      [23, 19, 5, 3],
      [27, 21, 6, 4],
    ]);
    expect(parsed.map((level) => level.name)).toEqual(['First Light', 'Lantern Halls', 'Hollow Dark']);
  });

  it('grow harder: more ghosts, faster ghosts, shorter fright, more lamps than the level before', () => {
    for (let index = 1; index < parsed.length; index += 1) {
      const previous = parsed[index - 1]!;
      const level = parsed[index]!;
      expect(level.ghostStarts.length).toBeGreaterThan(previous.ghostStarts.length);
      expect(level.settings.ghostSpeed).toBeGreaterThan(previous.settings.ghostSpeed);
      expect(level.settings.frightenedSeconds).toBeLessThan(previous.settings.frightenedSeconds);
      expect(level.lamps.length).toBeGreaterThan(previous.lamps.length);
      expect(level.width * level.height).toBeGreaterThan(previous.width * previous.height);
    }
    // The player can always outrun the ghosts, if only just.
    for (const level of parsed) expect(level.settings.ghostSpeed).toBeLessThan(level.settings.playerSpeed);
  });

  it('fit in one draw\'s lights (so every object gets all of them), with a power orb near each corner', () => {
    for (const level of parsed) {
      expect(PLAYER_LIGHT_COUNT + level.lamps.length + level.settings.ghostLights).toBeLessThanOrEqual(MAX_LIGHT_COUNT);
      expect(level.powerCount).toBe(4);
      const orbs = level.tiles.flatMap((tile, index) => (tile === 'power' ? [{ column: index % level.width, row: Math.floor(index / level.width) }] : []));
      const corners = [
        [0, 0],
        [level.width - 1, 0],
        [0, level.height - 1],
        [level.width - 1, level.height - 1],
      ];
      for (const [column, row] of corners) {
        expect(orbs.some((orb) => Math.abs(orb.column - column!) <= 3 && Math.abs(orb.row - row!) <= 4)).toBe(true);
      }
    }
  });

  it('are mazes: no 2×2 open area outside the ghost house, no dead end, the player starts below the house', () => {
    for (const level of parsed) {
      const open = (column: number, row: number): boolean => isWalkable(tileAt(level, column, row));
      for (let row = -1; row < level.height; row += 1) {
        for (let column = -1; column < level.width; column += 1) {
          const square = [
            [column, row],
            [column + 1, row],
            [column, row + 1],
            [column + 1, row + 1],
          ] as const;
          const inHouse = square.some(([c, r]) => tileAt(level, c, r) === 'house');
          if (!inHouse) expect(square.every(([c, r]) => open(c, r)), `${level.file}: 2×2 open at column ${column + 1}, row ${row + 1}`).toBe(false);
          if (open(column, row) && tileAt(level, column, row) !== 'house') {
            const exits = [open(column, row - 1), open(column + 1, row), open(column, row + 1), open(column - 1, row)].filter(Boolean);
            expect(exits.length, `${level.file}: dead end at column ${column + 1}, row ${row + 1}`).toBeGreaterThan(1);
          }
        }
      }
      const houseRows = level.ghostStarts.map((cell) => cell.row);
      expect(level.playerStart.row).toBeGreaterThan(Math.max(...houseRows));
      expect(level.playerStart.column).toBe((level.width - 1) / 2);
    }
  });

  it('read the same with CRLF line endings as with LF', () => {
    BUNDLED_LEVELS.forEach(({ file }, index) => {
      const crlf = readBundled(file).replace(/\r?\n/g, '\r\n');
      expect(parseLevel(crlf, file)).toEqual(parsed[index]);
    });
  });
});

describe('a level that parses', () => {
  it('is the grid alone when the file has no ---, with the default settings and the file name as its name', () => {
    const level = parseLevel(SMALLEST, 'levels/tiny.txt');
    expect(level).toEqual<Level>({
      file: 'levels/tiny.txt',
      name: 'tiny',
      width: 5,
      height: 3,
      tiles: ['wall', 'wall', 'wall', 'wall', 'wall', 'wall', 'player', 'pellet', 'house', 'wall', 'wall', 'wall', 'wall', 'wall', 'wall'],
      playerStart: { column: 1, row: 1 },
      ghostStarts: [{ column: 3, row: 1 }],
      lamps: [],
      pelletCount: 1,
      powerCount: 0,
      settings: { ...DEFAULT_LEVEL_SETTINGS },
    });
    expect(DEFAULT_LEVEL_SETTINGS).toEqual({ playerSpeed: 4, ghostSpeed: 3.2, frightenedSeconds: 6, ghostLights: 2, lampFalloff: 0.3 });
  });

  it("is the README's example, so the documentation cannot drift from the parser", () => {
    const readme = readBundled('levels/README.md');
    const example = readme.split('```text\n')[1]!.split('```')[0]!;
    const level = parseLevel(example, 'levels/tiny.txt');
    expect([level.name, level.width, level.height, level.ghostStarts.length, level.lamps.length]).toEqual(['Tiny', 9, 7, 1, 1]);
    expect(level.settings).toEqual({ ...DEFAULT_LEVEL_SETTINGS, ghostSpeed: 2.5 });
  });

  it('reads every header key, skipping comments and blank lines, and a blank line before the grid', () => {
    const text = lines(
      '; a comment',
      '  name :  The Crypt  ',
      '',
      'player-speed: 5.5',
      '  ; an indented comment',
      'ghost-speed: 12',
      'frightened-seconds: 0',
      'ghost-lights: 4',
      'lamp-falloff: 2.5',
      '---',
      '',
      SMALLEST,
    );
    const level = parseLevel(text, FILE);
    expect(level.name).toBe('The Crypt');
    expect(level.settings).toEqual({ playerSpeed: 5.5, ghostSpeed: 12, frightenedSeconds: 0, ghostLights: 4, lampFalloff: 2.5 });
    expect(level.height).toBe(3);
  });

  it('ignores a trailing newline, trailing blank lines and a byte-order mark', () => {
    const plain = parseLevel(SMALLEST, FILE);
    expect(parseLevel(`${SMALLEST}\n`, FILE)).toEqual(plain);
    expect(parseLevel(`${SMALLEST}\r\n\r\n   \n\n`, FILE)).toEqual(plain);
    expect(parseLevel(`\uFEFF${SMALLEST}`, FILE)).toEqual(plain);
  });

  it('aims each lamp into its first open neighbour of north, east, south, west', () => {
    const level = parseLevel(lines('##L##', '#P.GL', 'L.o.#', '#####'), FILE);
    expect(level.lamps).toEqual([
      { cell: { column: 2, row: 0 }, facing: { column: 2, row: 1 } }, // north is outside: south
      { cell: { column: 4, row: 1 }, facing: { column: 3, row: 1 } }, // only west is open
      { cell: { column: 0, row: 2 }, facing: { column: 1, row: 2 } }, // north is a wall: east
    ]);
    expect(level.powerCount).toBe(1);
  });

  it('takes exactly MAX_LIGHT_COUNT lights: 1 player + 4 ghost lights + 3 lamps', () => {
    const level = parseLevel(lines('ghost-lights: 4', '---', '#LLL#', '#P.G#', '#####'), FILE);
    expect(level.lamps).toHaveLength(3);
  });

  it('takes the largest maze, 40×40, and 8 ghosts', () => {
    const row = `#${' '.repeat(MAX_LEVEL_SIDE - 2)}#`;
    const grid = [
      '#'.repeat(MAX_LEVEL_SIDE),
      `#P.${'G'.repeat(MAX_GHOSTS)}${' '.repeat(MAX_LEVEL_SIDE - 4 - MAX_GHOSTS)}#`,
      ...Array.from({ length: MAX_LEVEL_SIDE - 3 }, () => row),
      '#'.repeat(MAX_LEVEL_SIDE),
    ];
    const level = parseLevel(lines(...grid), FILE);
    expect([level.width, level.height, level.ghostStarts.length]).toEqual([40, 40, 8]);
  });
});

describe('the grid helpers', () => {
  const level = parseLevel(lines('##L##', '#P.G#', '# o #', '#####'), FILE);

  it('tileAt reads the grid, and outside it is wall', () => {
    expect(tileAt(level, 1, 1)).toBe('player');
    expect(tileAt(level, 2, 0)).toBe('lamp');
    expect(tileAt(level, 2, 2)).toBe('power');
    expect(tileAt(level, 1, 2)).toBe('empty');
    for (const [column, row] of [
      [-1, 1],
      [5, 1],
      [1, -1],
      [1, 4],
      [1.5, 1],
      [Number.NaN, 1],
    ] as const) {
      expect(tileAt(level, column, row)).toBe('wall');
    }
  });

  it('isWalkable: walls and lamps block, every other tile is floor', () => {
    expect((['wall', 'lamp', 'pellet', 'power', 'empty', 'player', 'house'] as const).map(isWalkable)).toEqual([
      false,
      false,
      true,
      true,
      true,
      true,
      true,
    ]);
  });
});

describe('a bad level file is refused with its exact message', () => {
  it('is a LevelError, a GhostlightInputError, with the file, line and column as fields', () => {
    const error = errorOf(lines('#####', '#P.x#', '#####'), 'levels/level1.txt');
    expect(error).toBeInstanceOf(GhostlightInputError);
    expect(error.name).toBe('LevelError');
    expect([error.file, error.line, error.column]).toEqual(['levels/level1.txt', 2, 4]);
    expect(error.message).toBe('levels/level1.txt:2:4: unknown character "x"; expected one of # L . o P G or space');
  });

  it('counts lines in the file, header included', () => {
    expect(messageOf(lines('name: Lines', '; comment', '---', '#######', '#P..Gx#', '#######'))).toBe(
      'levels/bad.txt:5:6: unknown character "x"; expected one of # L . o P G or space',
    );
  });

  it('a tab', () => {
    expect(messageOf(lines('#####', '#P\tG#', '#####'))).toBe(
      'levels/bad.txt:2:3: unknown character "\\t" (a tab; use spaces); expected one of # L . o P G or space',
    );
  });

  it('a stray carriage return, and a character outside the basic plane', () => {
    expect(messageOf(lines('#####', '#P\r.G#', '#####'))).toBe(
      'levels/bad.txt:2:3: unknown character "\\r"; expected one of # L . o P G or space',
    );
    expect(messageOf(lines('#####', '#P.G👻', '#####'))).toBe(
      'levels/bad.txt:2:5: unknown character "👻"; expected one of # L . o P G or space',
    );
  });

  it('a row shorter or longer than the first', () => {
    const header = ['name: Ragged', '---'];
    expect(messageOf(lines(...header, '#######', '#P..G#', '#######'))).toBe('levels/bad.txt:4:7: line 4 has 6 tiles; expected 7 like line 3');
    expect(messageOf(lines(...header, '#######', '#P..G.##', '#######'))).toBe('levels/bad.txt:4:8: line 4 has 8 tiles; expected 7 like line 3');
  });

  it('a blank line inside the grid', () => {
    expect(messageOf(lines('#####', '#P.G#', '', '#####'))).toBe('levels/bad.txt:3:1: line 3 has 0 tiles; expected 5 like line 1');
  });

  it('no player start', () => {
    expect(messageOf(lines('#####', '#..G#', '#####'))).toBe('levels/bad.txt:1:1: no player start; expected exactly one P');
  });

  it('two player starts, pointing at the second', () => {
    expect(messageOf(lines('#######', '#P.G..#', '#...P.#', '#######'))).toBe(
      'levels/bad.txt:3:5: a second player start (the first is at line 2, column 2); expected exactly one P',
    );
  });

  it('no ghost house', () => {
    expect(messageOf(lines('#####', '#P..#', '#####'))).toBe(
      'levels/bad.txt:1:1: no ghost house; expected 1 to 8 G tiles (one ghost starts on each)',
    );
  });

  it('too many ghosts, pointing at the ninth', () => {
    expect(messageOf(lines('#############', '#P.GGGGGGGGG#', '#############'))).toBe(
      'levels/bad.txt:2:12: ghost-house tile 9: too many ghosts; expected 1 to 8 G tiles (one ghost starts on each)',
    );
  });

  it('no pellet', () => {
    expect(messageOf(lines('#####', '#PoG#', '#####'))).toBe('levels/bad.txt:1:1: no pellets; expected at least one . for the player to eat');
  });

  it('a pellet or power orb no path reaches, pointing at the first in reading order', () => {
    expect(messageOf(lines('#######', '#PG#. #', '#####.#', '#######'))).toBe(
      'levels/bad.txt:2:5: a pellet no path reaches from the player start (line 2, column 2); ' +
        'expected every pellet and power orb to be reachable, so the level can be finished',
    );
    // Diagonal steps are not paths, and a lamp blocks like a wall.
    expect(messageOf(lines('#######', '#P.G#o#', '####oL#', '#######'))).toBe(
      'levels/bad.txt:2:6: a power orb no path reaches from the player start (line 2, column 2); ' +
        'expected every pellet and power orb to be reachable, so the level can be finished',
    );
  });

  it('a ghost-house tile no path reaches', () => {
    expect(messageOf(lines('#######', '#P.#G #', '#######'))).toBe(
      'levels/bad.txt:2:5: a ghost-house tile no path reaches from the player start (line 2, column 2); ' +
        'expected the ghost house to open into the maze, so its ghosts can get out',
    );
  });

  it('a maze wider or higher than 40, pointing at the first tile beyond the limit', () => {
    const wide = `#P.G${'#'.repeat(MAX_LEVEL_SIDE - 3)}`;
    expect(messageOf(lines('; wide', '---', '#'.repeat(41), wide, '#'.repeat(41)))).toBe(
      'levels/bad.txt:3:41: the maze is 41 tiles wide; expected 3 to 40 tiles',
    );
    const tall = ['#####', '#P.G#', ...Array.from({ length: MAX_LEVEL_SIDE - 1 }, () => '#####')];
    expect(messageOf(lines(...tall))).toBe('levels/bad.txt:41:1: the maze is more than 40 rows high; expected 3 to 40 rows');
  });

  it('a maze narrower or lower than 3', () => {
    expect(MIN_LEVEL_SIDE).toBe(3);
    expect(messageOf(lines('##', 'PG', '.#'))).toBe('levels/bad.txt:1:3: the maze is 2 tiles wide; expected 3 to 40 tiles');
    expect(messageOf(lines('#P.G#', '#####'))).toBe('levels/bad.txt:2:1: the maze is 2 rows high; expected 3 to 40 rows');
  });

  it('more lamps than the scene\'s light limit leaves, pointing at the first lamp over it', () => {
    // 40 wide: seven rows of 37 lamps, each between two open corridors (joined at the east end),
    // 259 lamps in all.
    const lampRow = `#${'L'.repeat(37)}.#`;
    const open = `#${'.'.repeat(38)}#`;
    const grid = ['#'.repeat(40), lampRow, `#P.G${'.'.repeat(35)}#`];
    for (let k = 1; k < 7; k++) grid.push(lampRow, open);
    grid.push('#'.repeat(40));
    // 1 + 2 + 253 = 256: lamp 254, the 32nd of the seventh lamp row (file line 14), is the first over.
    expect(messageOf(lines(...grid))).toBe(
      'levels/bad.txt:14:33: lamp 254 is over the light budget: 1 player light + 2 ghost lights + 259 lamps = 262; ' +
        'expected at most 256 lights (SCENE_LIGHT_LIMIT), so at most 253 lamps with ghost-lights: 2',
    );
  });

  it('takes more lamps than one draw can evaluate: 64, with 8 ghosts (e2e/levels/sixtyFourLamps.txt)', () => {
    const level = parseLevel(readFileSync(new URL('../../e2e/levels/sixtyFourLamps.txt', import.meta.url), 'utf8'), 'e2e/levels/sixtyFourLamps.txt');
    expect([level.lamps.length, level.ghostStarts.length, level.settings.ghostLights, level.settings.lampFalloff]).toEqual([64, 8, 2, 8]);
  });

  it('a lamp with no open neighbour', () => {
    expect(messageOf(lines('L####', '#P.G#', '#####'))).toBe(
      'levels/bad.txt:1:1: lamp with no open neighbour; expected a floor tile (not # or L) north, east, south or west of it to shine into',
    );
  });

  it('an empty file, or a header with no grid', () => {
    const empty = 'levels/bad.txt:1:1: empty file; expected a maze grid, rows of # L . o P G or space';
    expect(messageOf('')).toBe(empty);
    expect(messageOf('\r\n\n  \n')).toBe(empty);
    expect(messageOf(lines('name: Nothing', '---', '', ''))).toBe(
      "levels/bad.txt:2:1: no maze grid after the header's ---; expected rows of # L . o P G or space",
    );
  });

  it('a file over 64 KiB, before reading it', () => {
    expect(MAX_LEVEL_FILE_BYTES).toBe(65536);
    expect(messageOf('#'.repeat(70000))).toBe(
      'levels/bad.txt:1:1: file is over 65536 characters long; expected at most 65536 bytes (64 KiB)',
    );
    // 40,000 characters, but 80,000 bytes in UTF-8.
    expect(messageOf('é'.repeat(40000))).toBe('levels/bad.txt:1:1: file is 80000 bytes long; expected at most 65536 bytes (64 KiB)');
  });

  describe('header errors', () => {
    const withHeader = (...header: string[]): string => lines(...header, '---', SMALLEST);

    it('an unknown key', () => {
      expect(messageOf(withHeader('name: A', '  speed: 4'))).toBe(
        'levels/bad.txt:2:3: unknown key "speed"; expected one of name, player-speed, ghost-speed, frightened-seconds, ghost-lights, lamp-falloff',
      );
    });

    it('a key given twice', () => {
      expect(messageOf(withHeader('ghost-speed: 3', '; again:', 'ghost-speed: 4'))).toBe(
        'levels/bad.txt:3:1: key "ghost-speed" given again (first on line 1); expected each key at most once',
      );
    });

    it('a line that is not key: value', () => {
      expect(messageOf(withHeader('#####'))).toBe(
        'levels/bad.txt:1:1: header line "#####" has no ":"; expected "key: value", a ; comment, or --- to end the header',
      );
    });

    it('a value that is not a number, or out of range', () => {
      expect(messageOf(withHeader('player-speed: fast'))).toBe(
        'levels/bad.txt:1:15: player-speed is "fast"; expected a number from 1 to 12 (tiles per second)',
      );
      expect(messageOf(withHeader('ghost-speed:   13'))).toBe(
        'levels/bad.txt:1:16: ghost-speed is "13"; expected a number from 1 to 12 (tiles per second)',
      );
      expect(messageOf(withHeader('ghost-speed: 0.5'))).toBe(
        'levels/bad.txt:1:14: ghost-speed is "0.5"; expected a number from 1 to 12 (tiles per second)',
      );
      expect(messageOf(withHeader('frightened-seconds: -1'))).toBe(
        'levels/bad.txt:1:21: frightened-seconds is "-1"; expected a number from 0 to 30 (seconds)',
      );
      expect(messageOf(withHeader('frightened-seconds: 1e1'))).toBe(
        'levels/bad.txt:1:21: frightened-seconds is "1e1"; expected a number from 0 to 30 (seconds)',
      );
      expect(messageOf(withHeader('ghost-lights: 2.5'))).toBe(
        'levels/bad.txt:1:15: ghost-lights is "2.5"; expected a whole number from 0 to 4 (ghost lights shining at once)',
      );
      expect(messageOf(withHeader('ghost-lights: 5'))).toBe(
        'levels/bad.txt:1:15: ghost-lights is "5"; expected a whole number from 0 to 4 (ghost lights shining at once)',
      );
    });

    it('an empty value points just past the colon', () => {
      expect(messageOf(withHeader('player-speed:'))).toBe(
        'levels/bad.txt:1:14: player-speed is ""; expected a number from 1 to 12 (tiles per second)',
      );
      expect(messageOf(withHeader('name:   '))).toBe('levels/bad.txt:1:9: name is ""; expected text of 1 to 60 characters');
    });
  });

  it('the same error, at the same line and column, with CRLF line endings', () => {
    const lf = lines('name: Ragged', '---', '#######', '#P..G#', '#######');
    expect(messageOf(lf.replace(/\n/g, '\r\n'))).toBe(messageOf(lf));
  });
});

describe('any text', () => {
  /** Where an error may point: a line of the file, and a column on it or just past its end. */
  function expectInsideText(error: LevelError, text: string): void {
    const fileLines = text.split('\n').map((line) => line.replace(/\r$/, ''));
    expect(error.line).toBeGreaterThanOrEqual(1);
    expect(error.line).toBeLessThanOrEqual(fileLines.length);
    expect(error.column).toBeGreaterThanOrEqual(1);
    expect(error.column).toBeLessThanOrEqual(fileLines[error.line - 1]!.length + 1);
    expect(error.message.startsWith(`${FILE}:${error.line}:${error.column}: `)).toBe(true);
  }

  function parsesOrLevelError(text: string): void {
    try {
      parseLevel(text, FILE);
    } catch (error) {
      if (!(error instanceof LevelError)) throw error;
      expectInsideText(error, text);
    }
  }

  it('either parses or throws a LevelError that points inside the text (random characters)', () => {
    const unit = fc.constantFrom('#', 'L', '.', 'o', ' ', 'P', 'G', '\n', '\r\n', '\t', ':', ';', '-', '---\n', 'x', '1', '\uFEFF');
    fc.assert(fc.property(fc.string({ unit, maxLength: 200 }), parsesOrLevelError), { numRuns: 2000 });
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 200 }), parsesOrLevelError), { numRuns: 500 });
  });

  it('either parses or throws a LevelError that points inside the text (a bundled level, mutated)', () => {
    const original = readBundled('levels/level1.txt');
    const edit = fc.record({
      at: fc.nat({ max: original.length - 1 }),
      remove: fc.nat({ max: 3 }),
      insert: fc.string({ unit: fc.constantFrom('#', 'L', '.', 'o', ' ', 'P', 'G', '\n', 'x', '9', ':'), maxLength: 3 }),
    });
    fc.assert(
      fc.property(fc.array(edit, { minLength: 1, maxLength: 4 }), (edits) => {
        let text = original;
        for (const { at, remove, insert } of edits) {
          const position = Math.min(at, text.length);
          text = text.slice(0, position) + insert + text.slice(position + remove);
        }
        parsesOrLevelError(text);
      }),
      { numRuns: 2000 },
    );
  });
});
