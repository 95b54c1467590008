// A level: the maze grid parsed from a text file in public/levels/ (format: public/levels/README.md),
// and the parser that refuses any file the game could not play, saying where and why.

import { SCENE_LIGHT_LIMIT } from '../lighting/limits.js';
import { GhostlightInputError } from '../core/errors.js';
import { escapeCodePoint, quoteText, showCodePoint } from '../core/describe.js';

export type Tile = 'wall' | 'lamp' | 'pellet' | 'power' | 'empty' | 'player' | 'house';

/** The tile at (column, row); everything outside the grid is wall, so no one can walk off it. */
export function tileAt(level: Pick<Level, 'width' | 'height' | 'tiles'>, column: number, row: number): Tile {
  if (!Number.isInteger(column) || !Number.isInteger(row)) return 'wall';
  if (column < 0 || row < 0 || column >= level.width || row >= level.height) return 'wall';
  return level.tiles[row * level.width + column] ?? 'wall';
}

/** Walls and lamps (a lamp is a wall with a light on it) block; every other tile is floor. */
export function isWalkable(tile: Tile): boolean {
  return tile !== 'wall' && tile !== 'lamp';
}

export interface Cell {
  column: number;
  row: number;
}

export interface LevelSettings {
  /** Tiles per second. */
  playerSpeed: number;
  ghostSpeed: number;
  /** How long a power orb makes the ghosts vulnerable. */
  frightenedSeconds: number;
  /** How many ghost lights the GhostSystem lets shine at once. */
  ghostLights: number;
  /**
   * The d² term of each lamp's attenuation (lamp-falloff): (falloff, 0.25, 1). Higher is a shorter
   * reach, for levels with many lamps, each of which then lights only the corridor it stands in.
   */
  lampFalloff: number;
}

export interface Level {
  /** Where it came from, as error messages name it ("levels/level1.txt"). */
  file: string;
  name: string;
  width: number;
  height: number;
  /** Row-major: tiles[row * width + column]; row 0 is the file's first grid line (north, -z). */
  tiles: readonly Tile[];
  playerStart: Cell;
  /** One ghost starts on each ghost-house tile, in reading order. */
  ghostStarts: readonly Cell[];
  /** Wall lamps: the wall cell and the open neighbour its light shines into. */
  lamps: readonly { cell: Cell; facing: Cell }[];
  pelletCount: number;
  powerCount: number;
  settings: LevelSettings;
}

// The parser. Every refusal is a LevelError naming the file, line and column (1-based, counted in
// the file as an editor shows it, header lines included) and saying what it found and what it
// expected, so a level author can fix the file without reading this code.


/** Smallest width and height: anything narrower has no room for a wall around a corridor. */
export const MIN_LEVEL_SIDE = 3;
/** Largest width and height; keeps the maze's meshes and path searches small. */
export const MAX_LEVEL_SIDE = 40;
/** Most ghost-house tiles (one ghost starts on each). */
export const MAX_GHOSTS = 8;
/** A file longer than this (in UTF-8 bytes) is refused unread: no level needs more than 40×40 tiles and a header. */
export const MAX_LEVEL_FILE_BYTES = 64 * 1024;
/** Lights every level has besides its lamps and ghost lights: the player's own. */
export const PLAYER_LIGHT_COUNT = 1;

export const DEFAULT_LEVEL_SETTINGS: Readonly<LevelSettings> = Object.freeze({
  playerSpeed: 4,
  ghostSpeed: 3.2,
  frightenedSeconds: 6,
  ghostLights: 2,
  lampFalloff: 0.3,
});

export class LevelError extends GhostlightInputError {
  override name = 'LevelError';
  constructor(
    readonly file: string,
    readonly line: number,
    readonly column: number,
    readonly problem: string,
  ) {
    super(`${file}:${line}:${column}: ${problem}`);
  }
}

const TILE_OF_CHARACTER: Readonly<Record<string, Tile>> = {
  '#': 'wall',
  L: 'lamp',
  '.': 'pellet',
  o: 'power',
  ' ': 'empty',
  P: 'player',
  G: 'house',
};
const TILE_CHARACTERS = '# L . o P G or space';

interface NumberKey {
  field: keyof LevelSettings;
  min: number;
  max: number;
  whole: boolean;
  /** What the number means, for the error message. */
  meaning: string;
}

const NUMBER_KEYS: Readonly<Record<string, NumberKey>> = {
  'player-speed': { field: 'playerSpeed', min: 1, max: 12, whole: false, meaning: 'tiles per second' },
  'ghost-speed': { field: 'ghostSpeed', min: 1, max: 12, whole: false, meaning: 'tiles per second' },
  'frightened-seconds': { field: 'frightenedSeconds', min: 0, max: 30, whole: false, meaning: 'seconds' },
  'ghost-lights': { field: 'ghostLights', min: 0, max: 4, whole: true, meaning: 'ghost lights shining at once' },
  'lamp-falloff': { field: 'lampFalloff', min: 0, max: 100, whole: false, meaning: "the d² term of a lamp's attenuation" },
};
const KEYS = ['name', ...Object.keys(NUMBER_KEYS)];
/** Longest name: enough for a title, short enough to show on one line. */
const MAX_NAME_LENGTH = 60;
/** Longest `problem` of a LevelError (the message is `file:line:column: problem`). */
export const MAX_LEVEL_PROBLEM_LENGTH = 320;

/** One line of the file without its line ending, and its 1-based number. */
interface Line {
  number: number;
  text: string;
}

/**
 * Parses a level file (format: public/levels/README.md). `file` is how errors name it, and its
 * base name is the level's name when the header gives none.
 */
export function parseLevel(text: string, file: string): Level {
  // Called from JavaScript too (the library exports it): a wrong type is named, not a TypeError.
  if (typeof file !== 'string') {
    throw new GhostlightInputError(`parseLevel: file is ${typeof file}; expected a string naming the level in error messages, like "levels/mine.txt"`);
  }
  function fail(line: number, column: number, problem: string): never {
    throw new LevelError(file, line, column, problem);
  }
  if (typeof text !== 'string') fail(1, 1, `the level's text is ${text === null ? 'null' : typeof text}; expected the file's text as a string`);

  // text.length never exceeds the UTF-8 byte count, so the cheap test refuses a huge string
  // before encoding it.
  if (text.length > MAX_LEVEL_FILE_BYTES) {
    fail(1, 1, `file is over ${MAX_LEVEL_FILE_BYTES} characters long; expected at most ${MAX_LEVEL_FILE_BYTES} bytes (64 KiB)`);
  }
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > MAX_LEVEL_FILE_BYTES) {
    fail(1, 1, `file is ${bytes} bytes long; expected at most ${MAX_LEVEL_FILE_BYTES} bytes (64 KiB)`);
  }

  // An editor does not show a byte-order mark, so columns are counted after it.
  const body = text.startsWith('\uFEFF') ? text.slice(1) : text;
  // Old Mac line endings: the whole file would be one line, and its first error a riddle.
  if (!body.includes('\n') && body.includes('\r')) {
    fail(1, body.indexOf('\r') + 1, 'a carriage return (\\r) with no line feed after it: the file has CR-only line endings; expected lines to end in \\n or \\r\\n (save it with LF or CRLF line endings)');
  }
  const lines: Line[] = body.split('\n').map((raw, index) => ({
    number: index + 1,
    text: raw.endsWith('\r') ? raw.slice(0, -1) : raw,
  }));

  const separator = lines.findIndex((line) => line.text.trim() === '---');
  const settings = { ...DEFAULT_LEVEL_SETTINGS };
  let name = baseName(file);
  if (separator >= 0) {
    name = parseHeader(lines.slice(0, separator), settings, fail) ?? name;
  }

  // Blank lines around the maze are skipped (a blank line between the header's --- and the maze
  // reads naturally). Found by index, not shifted off one by one: 60,000 blank lines in a row
  // would otherwise cost seconds.
  let end = lines.length;
  while (end > separator + 1 && isBlank(lines[end - 1]!.text)) end -= 1;
  let start = separator + 1;
  while (start < end && isBlank(lines[start]!.text)) start += 1;
  const gridLines = lines.slice(start, end);
  if (gridLines.length === 0) {
    if (separator < 0) fail(1, 1, `empty file; expected a maze grid, rows of ${TILE_CHARACTERS}`);
    fail(lines[separator]!.number, 1, `no maze grid after the header's ---; expected rows of ${TILE_CHARACTERS}`);
  }

  const first = gridLines[0]!;
  const width = first.text.length;
  const tiles: Tile[] = [];
  gridLines.forEach((line, row) => {
    if (row === MAX_LEVEL_SIDE) {
      fail(line.number, 1, `the maze is more than ${MAX_LEVEL_SIDE} rows high; expected ${MIN_LEVEL_SIDE} to ${MAX_LEVEL_SIDE} rows`);
    }
    if (line.text.trim() === '---') {
      fail(
        line.number,
        line.text.indexOf('-') + 1,
        `a second --- (the header ended at line ${lines[separator]!.number}); expected the maze grid, rows of ${TILE_CHARACTERS}`,
      );
    }
    // Characters before lengths: a tab or a stray character is the likelier cause of a ragged row.
    for (let index = 0; index < line.text.length; index += 1) {
      const character = String.fromCodePoint(line.text.codePointAt(index)!);
      const tile = TILE_OF_CHARACTER[character];
      if (tile === undefined) {
        // A header without its --- is read as grid; say so rather than only refusing its first letter.
        const hint = separator < 0 && looksLikeHeaderLine(line.text) ? ' (this looks like a header line: a header ends with a line of ---)' : '';
        fail(line.number, index + 1, `unknown character ${describeCharacter(character)}; expected one of ${TILE_CHARACTERS}${hint}`);
      }
      tiles.push(tile);
    }
    if (row === 0 && width > MAX_LEVEL_SIDE) {
      fail(line.number, MAX_LEVEL_SIDE + 1, `the maze is ${width} tiles wide; expected ${MIN_LEVEL_SIDE} to ${MAX_LEVEL_SIDE} tiles`);
    }
    if (line.text.length !== width) {
      fail(
        line.number,
        Math.min(line.text.length, width) + 1,
        `line ${line.number} has ${line.text.length} tiles; expected ${width} like line ${first.number}`,
      );
    }
  });
  const height = gridLines.length;
  if (width < MIN_LEVEL_SIDE) {
    fail(first.number, width + 1, `the maze is ${width} tiles wide; expected ${MIN_LEVEL_SIDE} to ${MAX_LEVEL_SIDE} tiles`);
  }
  if (height < MIN_LEVEL_SIDE) {
    fail(gridLines[height - 1]!.number, 1, `the maze is ${height} rows high; expected ${MIN_LEVEL_SIDE} to ${MAX_LEVEL_SIDE} rows`);
  }

  const lineOf = (row: number): number => gridLines[row]!.number;
  const at = (cell: Cell): string => `line ${lineOf(cell.row)}, column ${cell.column + 1}`;

  let playerStart: Cell | undefined;
  const ghostStarts: Cell[] = [];
  const lampCells: Cell[] = [];
  let pelletCount = 0;
  let powerCount = 0;
  tiles.forEach((tile, index) => {
    const cell = { column: index % width, row: Math.floor(index / width) };
    switch (tile) {
      case 'player':
        if (playerStart) fail(lineOf(cell.row), cell.column + 1, `a second player start (the first is at ${at(playerStart)}); expected exactly one P`);
        playerStart = cell;
        break;
      case 'house':
        if (ghostStarts.length === MAX_GHOSTS) {
          fail(lineOf(cell.row), cell.column + 1, `ghost-house tile ${MAX_GHOSTS + 1}: too many ghosts; expected 1 to ${MAX_GHOSTS} G tiles (one ghost starts on each)`);
        }
        ghostStarts.push(cell);
        break;
      case 'lamp':
        lampCells.push(cell);
        break;
      case 'pellet':
        pelletCount += 1;
        break;
      case 'power':
        powerCount += 1;
        break;
      default:
        break;
    }
  });
  if (!playerStart) return fail(first.number, 1, 'no player start; expected exactly one P');
  if (ghostStarts.length === 0) fail(first.number, 1, `no ghost house; expected 1 to ${MAX_GHOSTS} G tiles (one ghost starts on each)`);
  if (pelletCount === 0) fail(first.number, 1, 'no pellets; expected at least one . for the player to eat');

  const lightBudget = SCENE_LIGHT_LIMIT - PLAYER_LIGHT_COUNT - settings.ghostLights;
  const lamps = lampCells.map((cell, index) => {
    if (index === lightBudget) {
      fail(
        lineOf(cell.row),
        cell.column + 1,
        `lamp ${index + 1} is over the light budget: ${PLAYER_LIGHT_COUNT} player light + ${settings.ghostLights} ghost lights + ` +
          `${lampCells.length} lamps = ${PLAYER_LIGHT_COUNT + settings.ghostLights + lampCells.length}; expected at most ` +
          `${SCENE_LIGHT_LIMIT} lights (SCENE_LIGHT_LIMIT), so at most ${lightBudget} lamps with ghost-lights: ${settings.ghostLights}`,
      );
    }
    // North, east, south, west: the order the format promises.
    const neighbours: Cell[] = [
      { column: cell.column, row: cell.row - 1 },
      { column: cell.column + 1, row: cell.row },
      { column: cell.column, row: cell.row + 1 },
      { column: cell.column - 1, row: cell.row },
    ];
    const facing = neighbours.find((n) => isWalkable(tileAt({ width, height, tiles }, n.column, n.row)));
    if (!facing) {
      return fail(lineOf(cell.row), cell.column + 1, 'lamp with no open neighbour; expected a floor tile (not # or L) north, east, south or west of it to shine into');
    }
    return { cell, facing };
  });

  const reached = reachableFrom(playerStart, width, height, tiles);
  tiles.forEach((tile, index) => {
    if (reached[index] || (tile !== 'pellet' && tile !== 'power' && tile !== 'house')) return;
    const cell = { column: index % width, row: Math.floor(index / width) };
    const what = tile === 'pellet' ? 'a pellet' : tile === 'power' ? 'a power orb' : 'a ghost-house tile';
    const expected =
      tile === 'house'
        ? 'expected the ghost house to open into the maze, so its ghosts can get out'
        : 'expected every pellet and power orb to be reachable, so the level can be finished';
    fail(lineOf(cell.row), cell.column + 1, `${what} no path reaches from the player start (${at(playerStart!)}); ${expected}`);
  });

  return {
    file,
    name,
    width,
    height,
    tiles,
    playerStart,
    ghostStarts,
    lamps,
    pelletCount,
    powerCount,
    settings,
  };
}

/** Reads the header's lines into settings; returns the name if it gives one. */
function parseHeader(
  lines: readonly Line[],
  settings: LevelSettings,
  fail: (line: number, column: number, problem: string) => never,
): string | undefined {
  let name: string | undefined;
  const seen = new Map<string, number>();
  for (const line of lines) {
    const trimmed = line.text.trim();
    if (trimmed === '' || trimmed.startsWith(';')) continue;
    const keyColumn = line.text.length - line.text.trimStart().length + 1;
    const colon = line.text.indexOf(':');
    if (colon < 0) {
      fail(line.number, keyColumn, `header line ${quoteText(trimmed)} has no ":"; expected "key: value", a ; comment, or --- to end the header`);
    }
    const key = line.text.slice(0, colon).trim();
    if (!KEYS.includes(key)) {
      fail(line.number, keyColumn, `unknown key ${quoteText(key)}; expected one of ${KEYS.join(', ')}`);
    }
    const firstLine = seen.get(key);
    if (firstLine !== undefined) {
      fail(line.number, keyColumn, `key "${key}" given again (first on line ${firstLine}); expected each key at most once`);
    }
    seen.set(key, line.number);

    const afterColon = line.text.slice(colon + 1);
    const valueColumn = colon + 2 + (afterColon.length - afterColon.trimStart().length);
    const value = afterColon.trim();
    if (key === 'name') {
      if (value === '' || value.length > MAX_NAME_LENGTH) {
        fail(line.number, valueColumn, `name is ${quoteText(value)}; expected text of 1 to ${MAX_NAME_LENGTH} characters`);
      }
      // The name is shown as the level's title: no control character or line break in it, and
      // something that shows (a name of zero-width spaces would be a blank title).
      const unshowable = UNSHOWABLE_IN_NAME.exec(value);
      if (unshowable) {
        fail(
          line.number,
          valueColumn + unshowable.index,
          `name has ${describeCharacter(unshowable[0])}; expected text without control characters, line breaks or broken surrogates`,
        );
      }
      if (!SHOWS_SOMETHING.test(value)) {
        fail(line.number, valueColumn, `name is ${quoteText(value)}, which shows nothing; expected text with at least one visible character`);
      }
      name = value;
      continue;
    }
    const spec = NUMBER_KEYS[key]!;
    const pattern = spec.whole ? /^[0-9]+$/ : /^[0-9]+(\.[0-9]+)?$/;
    const number = Number(value);
    if (!pattern.test(value) || number < spec.min || number > spec.max) {
      const kind = spec.whole ? 'a whole number' : 'a number';
      fail(line.number, valueColumn, `${key} is ${quoteText(value)}; expected ${kind} from ${spec.min} to ${spec.max} (${spec.meaning})`);
    }
    settings[spec.field] = number;
  }
  return name;
}

/** Which tiles a walk from start reaches, moving north, east, south and west through floor. */
function reachableFrom(start: Cell, width: number, height: number, tiles: readonly Tile[]): boolean[] {
  const reached = new Array<boolean>(tiles.length).fill(false);
  const queue = [start.row * width + start.column];
  reached[queue[0]!] = true;
  for (let head = 0; head < queue.length; head += 1) {
    const index = queue[head]!;
    const column = index % width;
    const row = Math.floor(index / width);
    const neighbours = [
      row > 0 ? index - width : -1,
      column < width - 1 ? index + 1 : -1,
      row < height - 1 ? index + width : -1,
      column > 0 ? index - 1 : -1,
    ];
    for (const next of neighbours) {
      if (next < 0 || reached[next] || !isWalkable(tiles[next]!)) continue;
      reached[next] = true;
      queue.push(next);
    }
  }
  return reached;
}

/** Lines of nothing but spaces before or after the maze are the editor's, not the maze's. */
function isBlank(text: string): boolean {
  return /^ *$/.test(text);
}

/** A header line before any ---: a ; comment or "key:". */
function looksLikeHeaderLine(text: string): boolean {
  return /^\s*(;|[A-Za-z][\w-]*\s*:)/.test(text);
}

/** Control characters, line and paragraph separators, and lone surrogates. */
const UNSHOWABLE_IN_NAME = /[\p{Cc}\p{Zl}\p{Zp}\p{Cs}]/u;
/** Anything but format characters, spaces and combining marks on their own. */
const SHOWS_SOMETHING = /[^\p{Cf}\p{Z}\p{M}\p{Cc}]/u;

/** Characters that show nothing, or not themselves, in a message: named by their code point. */
const NAMED_BY_CODE_POINT: readonly { pattern: RegExp; what: string }[] = [
  { pattern: /^\p{Cs}$/u, what: 'a lone surrogate: the text is not valid Unicode' },
  { pattern: /^\uFFFD$/u, what: 'the replacement character: the file is probably not UTF-8 text' },
  { pattern: /^\uFEFF$/u, what: 'a byte-order mark, allowed only as the first character of the file' },
  { pattern: /^[\p{Zl}\p{Zp}\u0085]$/u, what: 'a Unicode line break; expected lines to end in \\n or \\r\\n' },
  { pattern: /^\p{Cc}$/u, what: 'a control character' },
  { pattern: /^\p{Cf}$/u, what: 'an invisible formatting character' },
  { pattern: /^\p{Zs}$/u, what: 'a space other than the plain space' },
  { pattern: /^\p{M}$/u, what: 'a combining mark' },
];

function describeCharacter(character: string): string {
  if (character === '\t') return '"\\t" (a tab; use spaces)';
  const code = character.codePointAt(0)!;
  // A combining mark on its own would combine with the quote before it.
  const shown = `"${/^\p{M}$/u.test(character) ? escapeCodePoint(character) : showCodePoint(character)}"`;
  // Printable ASCII, and the C0 controls JSON escapes readably ("\r", "\u0001"), speak for themselves.
  if (code < 0x7f) return shown;
  const named = NAMED_BY_CODE_POINT.find(({ pattern }) => pattern.test(character));
  return named ? `${shown} (U+${code.toString(16).toUpperCase().padStart(4, '0')}, ${named.what})` : shown;
}

/** "levels/level1.txt" → "level1". */
function baseName(file: string): string {
  const last = file.slice(Math.max(file.lastIndexOf('/'), file.lastIndexOf('\\')) + 1);
  const dot = last.lastIndexOf('.');
  return dot > 0 ? last.slice(0, dot) : last;
}
