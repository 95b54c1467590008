// Fetching and parsing the level files before play starts, so that a bad file is reported at once
// (with its file, line and column) and moving on to the next level never waits on the network.

import { GhostlightInputError } from '../lighting/validate';
import { parseLevel, type Level } from '../game/level';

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

export async function loadLevel(file: string, baseUrl: string, fetchText: typeof fetch = fetch): Promise<Level> {
  checkLevelPath('loadLevel', file);
  let response: Response;
  try {
    response = await fetchText(new URL(file, baseUrl));
  } catch (error) {
    throw new GhostlightInputError(`${file}: could not be fetched (${error instanceof Error ? error.message : String(error)}); is the server running?`);
  }
  if (!response.ok) {
    throw new GhostlightInputError(`${file}: could not be loaded (HTTP ${response.status}); expected a level file under public/`);
  }
  return parseLevel(await response.text(), file);
}

/** Every file, in order; the first that fails is the error. */
export async function loadLevels(files: readonly string[], baseUrl: string, fetchText: typeof fetch = fetch): Promise<Level[]> {
  return Promise.all(files.map((file) => loadLevel(file, baseUrl, fetchText)));
}
