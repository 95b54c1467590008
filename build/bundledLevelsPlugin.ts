// A Vite plugin: the module `virtual:ghostlight-levels` holds the text of every level file in
// public/levels/, so the library can carry its levels compiled in (an embed fetches nothing) while
// the files stay where the game's page fetches them. Importing public/ files directly works, but
// Vite warns against it on every load.

import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';

const MODULE_ID = 'virtual:ghostlight-levels';
const RESOLVED_ID = `\0${MODULE_ID}`;
const LEVELS_DIRECTORY = fileURLToPath(new URL('../public/levels/', import.meta.url));

export function bundledLevelsPlugin(): Plugin {
  return {
    name: 'ghostlight-bundled-levels',
    resolveId(id) {
      return id === MODULE_ID ? RESOLVED_ID : null;
    },
    load(id) {
      if (id !== RESOLVED_ID) return null;
      const texts: Record<string, string> = {};
      for (const name of readdirSync(LEVELS_DIRECTORY).filter((file) => file.endsWith('.txt')).sort()) {
        const path = `${LEVELS_DIRECTORY}${name}`;
        // A level edited while the dev server runs reloads the module.
        this.addWatchFile(path);
        texts[`levels/${name}`] = readFileSync(path, 'utf8');
      }
      return `export default ${JSON.stringify(texts)};`;
    },
  };
}
