// The bundled levels' text, compiled into the code: an embedded game plays them without fetching
// anything from the host page's server. The game's own page fetches the same files from
// public/levels/ instead (and a test holds the two to the same list).

import level1 from '../../public/levels/level1.txt?raw';
import level2 from '../../public/levels/level2.txt?raw';
import level3 from '../../public/levels/level3.txt?raw';

/** By the file name BUNDLED_LEVELS gives each level. */
export const BUNDLED_LEVEL_TEXTS: Readonly<Record<string, string>> = Object.freeze({
  'levels/level1.txt': level1,
  'levels/level2.txt': level2,
  'levels/level3.txt': level3,
});
