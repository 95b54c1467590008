// Prints the size of the embedding library as an embedder downloads it (raw and gzip -9), and ends
// `npm run build`: it exits non-zero when the library build left something out, so that a broken
// library cannot pass behind a successful app build.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const library = join(root, 'dist/lib/ghostlight.js');
const required = [library, join(root, 'dist/lib/ghostlight.js.map'), join(root, 'dist/lib/types/embed/index.d.ts')];

const problems = [];
for (const file of required) {
  if (!existsSync(file) || !statSync(file).isFile()) problems.push(`${relative(root, file)} is missing`);
}

if (existsSync(library)) {
  const code = readFileSync(library, 'utf8');
  // Embedders run it under a strict Content-Security-Policy (no 'unsafe-eval'), and load it without
  // a bundler or import map, so it must neither evaluate strings nor import anything.
  const forbidden = [
    [/\beval\s*\(/, 'calls eval'],
    [/\bnew\s+Function\s*\(/, 'calls new Function'],
    [/^\s*import\s*[\w{*'"]/m, 'has a static import (not self-contained)'],
    [/\bimport\s*\(/, 'has a dynamic import (not one file)'],
    [/\brequire\s*\(/, 'calls require'],
    [/\bprocess\.env\b/, 'reads process.env (undefined in a browser)'],
  ];
  for (const [pattern, what] of forbidden) {
    const match = pattern.exec(code);
    if (match) {
      const line = code.slice(0, match.index).split('\n').length;
      problems.push(`dist/lib/ghostlight.js ${what} at line ${line}: ${code.split('\n')[line - 1].trim().slice(0, 120)}`);
    }
  }
  const raw = Buffer.byteLength(code);
  const gzip = gzipSync(code, { level: 9 }).length;
  console.log(`dist/lib/ghostlight.js  raw ${format(raw)}  gzip -9 ${format(gzip)}`);
}

if (problems.length > 0) {
  for (const problem of problems) console.error(`librarySize: ${problem}`);
  console.error('librarySize: run `npm run build` (the library is built by `vite build -c vite.lib.config.ts` and `tsc -p tsconfig.lib.json`).');
  process.exit(1);
}

function format(bytes) {
  return `${bytes} B (${(bytes / 1024).toFixed(2)} KiB)`;
}
