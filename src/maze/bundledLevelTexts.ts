// The bundled levels' text, compiled into the code (build/bundledLevelsPlugin.ts): an embedded
// game plays them without fetching anything from the host page's server. The game's own page
// fetches the same files from public/levels/ instead (and a test holds the two to the same list).

import levelFiles from 'virtual:ghostlight-levels';
import { BUNDLED_LEVELS } from './bundledLevels.js';

/** By the file name BUNDLED_LEVELS gives each level. */
export const BUNDLED_LEVEL_TEXTS: Readonly<Record<string, string>> = Object.freeze(
  Object.fromEntries(
    BUNDLED_LEVELS.map(({ file }) => {
      const text = levelFiles[file];
      if (text === undefined) throw new Error(`${file} is listed in BUNDLED_LEVELS but is not in public/levels/`);
      return [file, text];
    }),
  ),
);
