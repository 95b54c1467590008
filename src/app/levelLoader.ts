// Fetching and parsing the level files before play starts, so that a bad file is reported at once
// (with its file, line and column) and moving on to the next level never waits on the network.

import { GhostlightInputError } from '../core/errors.js';
import { parseLevel, type Level } from '../maze/level.js';

/** A level file path as the page may ask for it: relative to the site's root, a .txt file. */
const LEVEL_PATH = /^[A-Za-z0-9_\-]+(\/[A-Za-z0-9_\-]+)*\.txt$/;

export function isLevelPath(file: unknown): file is string {
  return typeof file === 'string' && LEVEL_PATH.test(file);
}

export function checkLevelPath(where: string, file: string): string {
  if (!isLevelPath(file)) {
    throw new GhostlightInputError(
      `${where}: level file is ${JSON.stringify(file)}; expected a path to a .txt file on this site, like "levels/level1.txt"`,
    );
  }
  return file;
}

/** A level to load: its text at hand, or where to fetch it. */
export interface LevelSource {
  /** How errors name it: "levels/level1.txt", its URL, or "inline level". */
  file: string;
  /** The level's text; when absent it is fetched from `url`. */
  text?: string;
  /** Where to fetch it from, relative to the base URL; default `file`. */
  url?: string;
}

/**
 * A site path ("levels/level1.txt", checked to be one) is fetched from the base URL; a source
 * with its text is parsed at once; a source with a URL is fetched from there.
 */
export async function loadLevel(source: string | LevelSource, baseUrl: string, fetchText: typeof fetch = fetch): Promise<Level> {
  const { file, text, url } = typeof source === 'string' ? { file: checkLevelPath('loadLevel', source), text: undefined, url: undefined } : source;
  if (text !== undefined) return parseLevel(text, file);
  let response: Response;
  try {
    response = await fetchText(new URL(url ?? file, baseUrl));
  } catch (error) {
    throw new GhostlightInputError(`${file}: could not be fetched (${error instanceof Error ? error.message : String(error)}); is the server running, and does it allow this page to read the file?`);
  }
  if (!response.ok) {
    throw new GhostlightInputError(`${file}: could not be loaded (HTTP ${response.status}); expected a level file at ${new URL(url ?? file, baseUrl).href}`);
  }
  return parseLevel(await response.text(), file);
}

/** Every level, in order; the first that fails is the error. */
export async function loadLevels(sources: readonly (string | LevelSource)[], baseUrl: string, fetchText: typeof fetch = fetch): Promise<Level[]> {
  return Promise.all(sources.map((source) => loadLevel(source, baseUrl, fetchText)));
}
