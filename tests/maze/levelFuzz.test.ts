// Hostile level text, fuzzed with fast-check: random bytes, hostile Unicode, every kind of line
// ending, files of megabytes, files of nothing, and the bundled levels broken one edit at a time.
// Whatever the text, parseLevel either returns a Level that an independent checker (below, which
// shares no code with src/maze/level.ts) finds sound and true to the text, or throws a LevelError
// that points inside the text, says what would be right, and stays short; never another error,
// never a slow parse.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BUNDLED_LEVELS } from '../../src/maze/bundledLevels';
import { DEFAULT_LEVEL_SETTINGS, LevelError, MAX_GHOSTS, MAX_LEVEL_FILE_BYTES, MAX_LEVEL_PROBLEM_LENGTH, MAX_LEVEL_SIDE, MIN_LEVEL_SIDE, parseLevel, type Level, type Tile } from '../../src/maze/level';
import { SCENE_LIGHT_LIMIT } from '../../src/lighting/limits';
import { GhostlightInputError } from '../../src/core/errors';

const FILE = 'levels/fuzz.txt';
/**
 * The longest one parse may take: a bound against hangs and runaway costs, not a benchmark. The
 * largest files under the limit parse in 0.4 to 21 ms (median of 21 runs on this 2-core machine,
 * shared and loaded; worst single run 76 ms), and the whole suite may run beside other work on
 * it. Before the parser found the blank lines around the grid by index, 60,000 of them took a
 * median 264 ms and up to 3.7 s: this bound catches only runs like the slowest, as timings here
 * are too noisy (medians varied tenfold) to test growth rates.
 */
const MAX_PARSE_MS = 1000;

const BUNDLED: readonly { file: string; text: string }[] = BUNDLED_LEVELS.map(({ file }) => ({
  file,
  text: readFileSync(new URL(`../../public/${file}`, import.meta.url), 'utf8'),
}));

const CHARACTER_OF_TILE: Readonly<Record<Tile, string>> = { wall: '#', lamp: 'L', pellet: '.', power: 'o', empty: ' ', player: 'P', house: 'G' };
const HEADER_NUMBERS: Readonly<Record<string, { field: keyof Level['settings']; min: number; max: number; whole: boolean }>> = {
  'player-speed': { field: 'playerSpeed', min: 1, max: 12, whole: false },
  'ghost-speed': { field: 'ghostSpeed', min: 1, max: 12, whole: false },
  'frightened-seconds': { field: 'frightenedSeconds', min: 0, max: 30, whole: false },
  'ghost-lights': { field: 'ghostLights', min: 0, max: 4, whole: true },
  'lamp-falloff': { field: 'lampFalloff', min: 0, max: 100, whole: false },
};

/** The file's lines as an editor shows them: no byte-order mark, no line ending. */
function editorLines(text: string): string[] {
  const body = text.startsWith('\uFEFF') ? text.slice(1) : text;
  return body.split('\n').map((line) => (line.endsWith('\r') ? line.slice(0, -1) : line));
}

const isOpen = (tile: Tile | undefined): boolean => tile !== undefined && tile !== 'wall' && tile !== 'lamp';

/**
 * Everything public/levels/README.md promises of a level that parsed, checked without the
 * parser's code: sizes, tiles, starts, counts, lamps, reachability, the light budget, and that
 * the grid and header are the text's own.
 */
function expectSoundLevel(level: Level, text: string, file: string): void {
  const { width, height, tiles } = level;
  expect(level.file).toBe(file);
  for (const side of [width, height]) {
    expect(Number.isInteger(side) && side >= MIN_LEVEL_SIDE && side <= MAX_LEVEL_SIDE).toBe(true);
  }
  expect(tiles).toHaveLength(width * height);
  const cellsOf = (wanted: Tile): { column: number; row: number }[] =>
    tiles.flatMap((tile, index) => (tile === wanted ? [{ column: index % width, row: Math.floor(index / width) }] : []));
  const tileAt = (column: number, row: number): Tile | undefined =>
    column >= 0 && row >= 0 && column < width && row < height ? tiles[row * width + column] : undefined;

  expect(cellsOf('player')).toEqual([level.playerStart]);
  expect(level.ghostStarts).toEqual(cellsOf('house'));
  expect(level.ghostStarts.length).toBeGreaterThanOrEqual(1);
  expect(level.ghostStarts.length).toBeLessThanOrEqual(MAX_GHOSTS);
  expect(level.pelletCount).toBe(cellsOf('pellet').length);
  expect(level.pelletCount).toBeGreaterThanOrEqual(1);
  expect(level.powerCount).toBe(cellsOf('power').length);

  // Each lamp shines into its first open neighbour of north, east, south, west.
  expect(level.lamps.map((lamp) => lamp.cell)).toEqual(cellsOf('lamp'));
  for (const { cell, facing } of level.lamps) {
    const first = [
      [0, -1],
      [1, 0],
      [0, 1],
      [-1, 0],
    ]
      .map(([dc, dr]) => ({ column: cell.column + dc!, row: cell.row + dr! }))
      .find(({ column, row }) => isOpen(tileAt(column, row)));
    expect(facing).toEqual(first);
  }

  // Reachability by sweeping the grid until nothing changes (the parser walks a queue instead).
  const reached = tiles.map((_, index) => index === level.playerStart.row * width + level.playerStart.column);
  for (let changed = true; changed; ) {
    changed = false;
    tiles.forEach((tile, index) => {
      if (reached[index] || !isOpen(tile)) return;
      const column = index % width;
      const row = Math.floor(index / width);
      const near = [tileAt(column, row - 1) && reached[index - width], tileAt(column + 1, row) && reached[index + 1], tileAt(column, row + 1) && reached[index + width], tileAt(column - 1, row) && reached[index - 1]];
      if (near.some(Boolean)) {
        reached[index] = true;
        changed = true;
      }
    });
  }
  tiles.forEach((tile, index) => {
    if (tile === 'pellet' || tile === 'power' || tile === 'house') expect(reached[index], `tile ${index} (${tile}) is reachable`).toBe(true);
  });

  const { settings } = level;
  for (const { field, min, max, whole } of Object.values(HEADER_NUMBERS)) {
    expect(settings[field] >= min && settings[field] <= max).toBe(true);
    if (whole) expect(Number.isInteger(settings[field])).toBe(true);
  }
  expect(1 + settings.ghostLights + level.lamps.length).toBeLessThanOrEqual(SCENE_LIGHT_LIMIT);
  expect(level.name.length).toBeGreaterThanOrEqual(1);

  // True to the text: the grid is the file's own lines, with nothing but blank lines around it,
  // and the header (everything before the first ---) gives the settings and the name.
  const lines = editorLines(text);
  const rows = Array.from({ length: height }, (_, row) => tiles.slice(row * width, (row + 1) * width).map((tile) => CHARACTER_OF_TILE[tile]).join(''));
  const separator = lines.findIndex((line) => line.trim() === '---');
  const gridStart = lines.findIndex((line, index) => index > separator && !/^ *$/.test(line));
  expect(lines.slice(gridStart, gridStart + height)).toEqual(rows);
  expect(lines.slice(gridStart + height).every((line) => /^ *$/.test(line))).toBe(true);
  const given = new Map<string, string>();
  for (const line of separator < 0 ? [] : lines.slice(0, separator)) {
    const match = /^\s*([^;:\s][^:]*?)\s*:\s*(.*?)\s*$/u.exec(line);
    if (match) given.set(match[1]!, match[2]!);
  }
  expect([...given.keys()].every((key) => key === 'name' || key in HEADER_NUMBERS)).toBe(true);
  for (const [key, { field }] of Object.entries(HEADER_NUMBERS)) {
    expect(settings[field]).toBe(given.has(key) ? Number(given.get(key)) : DEFAULT_LEVEL_SETTINGS[field]);
  }
  const base = file.slice(file.lastIndexOf('/') + 1).replace(/(.)\.[^.]*$/, '$1');
  expect(level.name).toBe(given.get('name') ?? base);
}

/** Raw in a message these would not show, or not as themselves (they are escaped instead). */
const UNSHOWABLE = /[\p{Cc}\p{Cf}\p{Zl}\p{Zp}\p{Cs}]|(?! )\p{Zs}/u;

/** A refusal as public/levels/README.md describes it: where, what, what would be right, and short. */
function expectClearError(error: unknown, text: string, file: string): asserts error is LevelError {
  if (!(error instanceof LevelError)) throw error;
  expect(error).toBeInstanceOf(GhostlightInputError);
  expect(error.name).toBe('LevelError');
  expect(error.file).toBe(file);
  const lines = editorLines(text);
  expect(Number.isInteger(error.line) && error.line >= 1 && error.line <= lines.length, `line ${error.line} of ${lines.length}`).toBe(true);
  const length = lines[error.line - 1]!.length;
  expect(Number.isInteger(error.column) && error.column >= 1 && error.column <= length + 1, `column ${error.column} of ${length}`).toBe(true);
  expect(error.message).toBe(`${file}:${error.line}:${error.column}: ${error.problem}`);
  expect(error.problem).toContain('expected');
  expect(error.problem.length, error.problem.slice(0, 200)).toBeLessThanOrEqual(MAX_LEVEL_PROBLEM_LENGTH);
  expect(UNSHOWABLE.test(error.problem), JSON.stringify(error.problem)).toBe(false);
}

type Outcome = { level: Level } | { error: LevelError };

/** Parses, times it, and holds the outcome to the checks above. */
function parseChecked(text: string, file = FILE): Outcome {
  const start = performance.now();
  let outcome: Outcome;
  try {
    outcome = { level: parseLevel(text, file) };
  } catch (error) {
    expectClearError(error, text, file);
    outcome = { error };
  }
  const took = performance.now() - start;
  expect(took, `parse of ${text.length} characters took ${took.toFixed(1)} ms`).toBeLessThan(MAX_PARSE_MS);
  if ('level' in outcome) expectSoundLevel(outcome.level, text, file);
  return outcome;
}

/** What two outcomes must share to count as the same: the Level, or the error's every field. */
function comparable(outcome: Outcome): unknown {
  if ('level' in outcome) return outcome.level;
  const { file, line, column, problem } = outcome.error;
  return { file, line, column, problem };
}

const RUNS = { numRuns: 400 };
/** Fast-check runs take a few seconds on this machine, several times that while it is busy. */
const SLOW = { timeout: 60_000 };

/** Characters a hostile file might hold: the format's own, and Unicode's traps. */
const HOSTILE_CHARACTERS = [
  '#', 'L', '.', 'o', ' ', 'P', 'G', ':', ';', '-', '\n', '\r\n', '\r', '\t',
  '\uFEFF', // a byte-order mark, anywhere
  '\u200B', '\u200C', '\u200D', '\u2060', // zero-width
  '\u202E', '\u202D', '\u200F', '\u2067', 'ש', 'م', // right-to-left overrides, marks and letters
  '\u0301', '\u0338', '\u20DD', // combining marks
  '😀', '👻', '\u{10FFFF}', '\u{E0001}', '\u{1D173}', // astral planes, a tag, a musical format character
  '\uD800', '\uDFFF', // lone surrogates
  '\u00A0', '\u3000', '\u2028', '\u2029', '\u0085', '\u007F', '\u0000', '\uFFFD', '\uFFFF',
];

describe('any text either parses into a sound level or is refused clearly', SLOW, () => {
  it('random bytes, decoded as UTF-8 (bad sequences become U+FFFD) and as Latin-1', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 600 }), (bytes) => {
        parseChecked(new TextDecoder('utf-8').decode(bytes));
        parseChecked(new TextDecoder('latin1').decode(bytes));
      }),
      RUNS,
    );
  });

  it('random Unicode: any code unit (lone surrogates too), any grapheme, and the hostile characters', () => {
    const hostile = fc.constantFrom(...HOSTILE_CHARACTERS);
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 300 }), (text) => void parseChecked(text)), RUNS);
    fc.assert(fc.property(fc.string({ unit: 'grapheme', maxLength: 300 }), (text) => void parseChecked(text)), RUNS);
    fc.assert(fc.property(fc.string({ unit: hostile, maxLength: 400 }), (text) => void parseChecked(text)), { numRuns: 1000 });
  });

  it('a playable level with hostile characters put anywhere in it, the header included', () => {
    const original = BUNDLED[0]!.text;
    fc.assert(
      fc.property(
        fc.array(fc.record({ at: fc.nat({ max: original.length }), insert: fc.constantFrom(...HOSTILE_CHARACTERS) }), { minLength: 1, maxLength: 3 }),
        (edits) => {
          let text = original;
          for (const { at, insert } of edits) text = text.slice(0, Math.min(at, text.length)) + insert + text.slice(Math.min(at, text.length));
          parseChecked(text);
        },
      ),
      RUNS,
    );
  });

  it('names a character that does not show by its code point, escaped, never raw', () => {
    const at = (character: string): string => (parseChecked(`#####\n#P${character}G#\n#####`) as { error: LevelError }).error.message;
    expect(at('\u200B')).toBe('levels/fuzz.txt:2:3: unknown character "\\u200b" (U+200B, an invisible formatting character); expected one of # L . o P G or space');
    expect(at('\u00A0')).toBe('levels/fuzz.txt:2:3: unknown character "\\u00a0" (U+00A0, a space other than the plain space); expected one of # L . o P G or space');
    expect(at('\u202E')).toContain('"\\u202e" (U+202E, an invisible formatting character)');
    expect(at('\uFEFF')).toContain('"\\ufeff" (U+FEFF, a byte-order mark, allowed only as the first character of the file)');
    expect(at('\u2028')).toContain('"\\u2028" (U+2028, a Unicode line break; expected lines to end in \\n or \\r\\n)');
    expect(at('\u0301')).toContain('"\\u0301" (U+0301, a combining mark)');
    expect(at('\uD800')).toContain('"\\ud800" (U+D800, a lone surrogate: the text is not valid Unicode)');
    expect(at('\uFFFD')).toContain('"\uFFFD" (U+FFFD, the replacement character: the file is probably not UTF-8 text)');
    expect(at('\u0085')).toContain('"\\u0085" (U+0085, a Unicode line break');
    expect(at('\u{E0001}')).toContain('"\\u{e0001}" (U+E0001, an invisible formatting character)');
    // Visible characters stay as they are.
    expect(at('ש')).toContain('unknown character "ש";');
  });

  it('refuses a name that would not show as a title, pointing at the character', () => {
    const named = (name: string): Outcome => parseChecked(`name: ${name}\n---\n#####\n#P.G#\n#####`);
    expect(comparable(named('A\u0007B'))).toMatchObject({ line: 1, column: 8, problem: 'name has "\\u0007"; expected text without control characters, line breaks or broken surrogates' });
    expect(comparable(named('Up\u2028Down'))).toMatchObject({ line: 1, column: 9 });
    expect(comparable(named('Half \uD83D'))).toMatchObject({ line: 1, column: 12 });
    expect(comparable(named('\u200B\u200B'))).toMatchObject({ line: 1, column: 7, problem: 'name is "\\u200b\\u200b", which shows nothing; expected text with at least one visible character' });
    // Right-to-left text, combining marks on a letter, emoji and zero-width joiners are a title.
    for (const name of ['שלום עולם', 'e\u0301te\u0301', '👻\u200D🔥 Haunt', '\u202Bمتاهة\u202C']) {
      expect((named(name) as { level: Level }).level.name).toBe(name);
    }
  });
});

describe('line endings', SLOW, () => {
  /** Every playable text here: the bundled levels and the README-sized smallest one. */
  const playable = [...BUNDLED.map(({ text }) => text), 'name: Small\n---\n#####\n#P.G#\n#####\n'];

  it('CRLF, or any mix of LF and CRLF, reads as the same Level as LF', () => {
    fc.assert(
      fc.property(fc.constantFrom(...playable), fc.infiniteStream(fc.boolean()), (text, crlf) => {
        const lf = parseChecked(text);
        const mixed = text.split('\n').reduce((joined, line) => `${joined}${crlf.next().value ? '\r\n' : '\n'}${line}`);
        expect(comparable(parseChecked(mixed))).toEqual(comparable(lf));
        expect(comparable(parseChecked(text.replace(/\n/g, '\r\n')))).toEqual(comparable(lf));
      }),
      { numRuns: 100 },
    );
  });

  it('CR-only line endings are refused at the first CR, saying what the file has and what it needs', () => {
    for (const { text } of BUNDLED) {
      const outcome = parseChecked(text.replace(/\n/g, '\r'));
      expect(comparable(outcome)).toEqual({
        file: FILE,
        line: 1,
        column: text.indexOf('\n') + 1,
        problem:
          'a carriage return (\\r) with no line feed after it: the file has CR-only line endings; expected lines to end in \\n or \\r\\n (save it with LF or CRLF line endings)',
      });
    }
  });

  it('a broken level reads as the same error, at the same line and column, in CRLF', () => {
    fc.assert(
      fc.property(brokenBundledLevel(), (text) => {
        expect(comparable(parseChecked(text.replace(/\r?\n/g, '\r\n')))).toEqual(comparable(parseChecked(text)));
      }),
      RUNS,
    );
  });
});

/** A bundled level with one edit: a character changed, inserted or deleted, or two lines swapped. */
function brokenBundledLevel(): fc.Arbitrary<string> {
  const character = fc.constantFrom('#', 'L', '.', 'o', ' ', 'P', 'G', '\n', '-', ':', ';', 'x', '9', '\t', '\r');
  return fc.constantFrom(...BUNDLED.map(({ text }) => text)).chain((text) =>
    fc.oneof(
      fc.record({ at: fc.nat({ max: text.length - 1 }), put: character }).map(({ at, put }) => text.slice(0, at) + put + text.slice(at + 1)),
      fc.record({ at: fc.nat({ max: text.length }), put: character }).map(({ at, put }) => text.slice(0, at) + put + text.slice(at)),
      fc.nat({ max: text.length - 1 }).map((at) => text.slice(0, at) + text.slice(at + 1)),
      fc.tuple(fc.nat({ max: 40 }), fc.nat({ max: 40 })).map(([a, b]) => {
        const lines = text.split('\n');
        const [i, j] = [a % lines.length, b % lines.length];
        [lines[i], lines[j]] = [lines[j]!, lines[i]!];
        return lines.join('\n');
      }),
    ),
  );
}

describe('the bundled levels, mutated', SLOW, () => {
  it('one character changed, inserted or deleted, or two lines swapped: a sound level or a clear error', () => {
    fc.assert(fc.property(brokenBundledLevel(), (text) => void parseChecked(text)), { numRuns: 1000 });
  });

  it('reaches both outcomes: many edited levels still parse (and pass the checker), and ten kinds of refusal', () => {
    let parsed = 0;
    const problems = new Set<string>();
    for (const text of fc.sample(brokenBundledLevel(), { numRuns: 600, seed: 7 })) {
      const outcome = parseChecked(text);
      if ('level' in outcome) parsed += 1;
      // The problem up to its first number or quote: "unknown character ", "a pellet no path reaches ...".
      else problems.add(outcome.error.problem.replace(/[\d"].*$/, ''));
    }
    // Measured with this seed: 186 parsed, 13 kinds (ragged rows, unknown characters and keys,
    // header lines, unreachable pellets, orbs and ghost houses, walled-in lamps, bad numbers...).
    expect(parsed).toBeGreaterThanOrEqual(50);
    expect(problems.size).toBeGreaterThanOrEqual(10);
  });
});

describe('huge files: refused quickly under a documented limit, with a short message', SLOW, () => {
  const refused = (text: string): LevelError => {
    const outcome = parseChecked(text);
    if (!('error' in outcome)) throw new Error('expected a refusal');
    return outcome.error;
  };

  it('a 10 MB line, 100,000 lines, a 5,000 × 5,000 maze', () => {
    expect(refused('#'.repeat(10_000_000)).message).toBe(
      `levels/fuzz.txt:1:1: file is over 65536 characters long; expected at most ${MAX_LEVEL_FILE_BYTES} bytes (64 KiB)`,
    );
    expect(refused('#####\n'.repeat(100_000)).problem).toMatch(/^file is over 65536 characters long/);
    const row = `#${'.'.repeat(4998)}#`;
    const maze = [row.replace(/\./g, '#'), `#P.G${'.'.repeat(4995)}#`, ...Array.from({ length: 4997 }, () => row), row.replace(/\./g, '#')].join('\n');
    expect(refused(maze).problem).toMatch(/^file is over 65536 characters long/);
  });

  it('the limit is bytes of UTF-8: exactly 64 KiB is read, one byte more is not', () => {
    const grid = '#####\n#P.G#\n#####\n';
    const filler = (bytes: number): string => `; ${'x'.repeat(bytes - 3)}\n`;
    const exact = `${filler(MAX_LEVEL_FILE_BYTES - grid.length - 4)}---\n${grid}`;
    expect(new TextEncoder().encode(exact).length).toBe(MAX_LEVEL_FILE_BYTES);
    expect('level' in parseChecked(exact)).toBe(true);
    // One more byte: a two-byte character in place of a one-byte one.
    expect(refused(exact.replace('x', 'é')).problem).toBe(`file is ${MAX_LEVEL_FILE_BYTES + 1} bytes long; expected at most 65536 bytes (64 KiB)`);
  });

  it('the largest files under the limit parse in time, and quote no more than the start of a long line', () => {
    const grid = '#####\n#P.G#\n#####';
    const cases = [
      `${'\n'.repeat(60_000)}${grid}`, // 60,000 blank lines before the grid
      `${' \n'.repeat(32_000)}${grid}`,
      `${';\n'.repeat(32_000)}---\n${grid}`, // only comments
      `${'\n'.repeat(32_000)}---\n${grid}${'\n   '.repeat(8_000)}`,
      `name: ${'n'.repeat(64_000)}\n---\n${grid}`,
      `${'k'.repeat(64_000)}: 1\n---\n${grid}`,
      `${'no colon '.repeat(7_000)}\n---\n${grid}`,
      `ghost-speed: ${'9'.repeat(64_000)}\n---\n${grid}`,
      `ghost-speed: 3${'\u200B'.repeat(21_000)}\n---\n${grid}`,
      '#'.repeat(65_000),
      `${'#'.repeat(40)}\n`.repeat(1_500),
      `#####\n${'#P.G#\n'.repeat(10_000)}`,
      'G'.repeat(65_000),
      `${'L'.repeat(39)}\n`.repeat(1_600),
      '\uD83D\uDC7B'.repeat(16_000),
    ];
    for (const text of cases) {
      expect(new TextEncoder().encode(text).length).toBeLessThanOrEqual(MAX_LEVEL_FILE_BYTES);
      parseChecked(text);
    }
    expect(refused(cases[4]!).problem).toBe('name is "nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn…" (64000 characters); expected text of 1 to 60 characters');
    expect(refused(cases[8]!).problem).toMatch(/^ghost-speed is "3(\\u200b){6}…" \(21001 characters\); expected a number from 1 to 12/);
  });

  it('random long lines and many lines: a sound level or a short, clear error', () => {
    const line = fc.oneof(
      fc.string({ unit: fc.constantFrom('#', '.', ' ', 'P', 'G', 'x', ':', '-'), maxLength: 30 }),
      fc.tuple(fc.constantFrom('#', ' ', '.', 'n', '\u00e9', '👻'), fc.integer({ min: 1_000, max: 20_000 })).map(([c, n]) => c.repeat(n)),
    );
    fc.assert(fc.property(fc.array(line, { maxLength: 12 }), (lines) => void parseChecked(lines.join('\n'))), { numRuns: 200 });
  });
});

describe('files of nothing', SLOW, () => {
  const nothing = fc.constantFrom('', ' ', '   ', '---', ' --- ', ';', '; a comment', ';---', '\t', '\r', 'name: Nothing', ':');

  it('any stack of empty lines, separators, comments and blank headers is refused, at a line it has', () => {
    fc.assert(
      fc.property(fc.array(nothing, { maxLength: 3000 }), fc.constantFrom('\n', '\r\n'), (lines, end) => {
        expect('error' in parseChecked(lines.join(end))).toBe(true);
      }),
      { numRuns: 200 },
    );
  });

  it('says which nothing it is', () => {
    const problemOf = (text: string): string => (parseChecked(text) as { error: LevelError }).error.message;
    const empty = 'levels/fuzz.txt:1:1: empty file; expected a maze grid, rows of # L . o P G or space';
    expect(problemOf('')).toBe(empty);
    expect(problemOf('\n'.repeat(20_000))).toBe(empty);
    expect(problemOf(' \r\n'.repeat(20_000))).toBe(empty);
    expect(problemOf('---')).toBe("levels/fuzz.txt:1:1: no maze grid after the header's ---; expected rows of # L . o P G or space");
    expect(problemOf('---\n'.repeat(10_000))).toBe(
      'levels/fuzz.txt:2:1: a second --- (the header ended at line 1); expected the maze grid, rows of # L . o P G or space',
    );
    expect(problemOf(`${';\n'.repeat(1000)}---\n  ---  `)).toBe(
      'levels/fuzz.txt:1002:3: a second --- (the header ended at line 1001); expected the maze grid, rows of # L . o P G or space',
    );
    // A header with no --- after it is read as grid: the message says what it looks like.
    expect(problemOf('; only comments\n; and more')).toBe(
      'levels/fuzz.txt:1:1: unknown character ";"; expected one of # L . o P G or space (this looks like a header line: a header ends with a line of ---)',
    );
    expect(problemOf('name: No Separator\n#####\n#P.G#\n#####')).toMatch(/^levels\/fuzz\.txt:1:1: unknown character "n"; .*a header ends with a line of ---\)$/);
  });
});

describe('not text at all (parseLevel is exported to JavaScript pages)', () => {
  it.each([undefined, null, 42, { length: 3 }, ['###']])('refuses %j as the text with a LevelError', (text) => {
    expect(() => parseLevel(text as unknown as string, FILE)).toThrow(LevelError);
    expect(() => parseLevel(text as unknown as string, FILE)).toThrow(/^levels\/fuzz\.txt:1:1: the level's text is \w+; expected the file's text as a string$/);
  });

  it('refuses a file name that is not a string', () => {
    expect(() => parseLevel('#####', 7 as unknown as string)).toThrow(
      new GhostlightInputError('parseLevel: file is number; expected a string naming the level in error messages, like "levels/mine.txt"'),
    );
  });
});
