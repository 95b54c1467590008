// Ends `npm run build:lib`: tsc writes a declaration for every source file the entry reaches, but a
// consumer's compiler reads only those the entry's declarations import. The others (the engine's
// internals) are deleted, so the package ships only the types of its API.
import { existsSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const types = join(dirname(fileURLToPath(import.meta.url)), '../dist/lib/types');
const entry = join(types, 'embed/index.d.ts');
if (!existsSync(entry)) {
  console.error(`pruneDeclarations: ${relative(process.cwd(), entry)} is missing; run tsc -p tsconfig.lib.json first`);
  process.exit(1);
}

// `from './x.js'` and `import('./x.js')`, in export and import statements and inline type references.
const SPECIFIER = /(?:from\s+|import\(\s*)['"](\.{1,2}\/[^'"]+)['"]/g;
const reached = new Set([entry]);
const queue = [entry];
while (queue.length > 0) {
  const file = queue.shift();
  for (const [, specifier] of readFileSync(file, 'utf8').matchAll(SPECIFIER)) {
    const target = normalize(join(dirname(file), specifier.replace(/\.js$/, '.d.ts')));
    if (!existsSync(target)) {
      console.error(`pruneDeclarations: ${relative(types, file)} imports '${specifier}', which has no declaration file`);
      process.exit(1);
    }
    if (!reached.has(target)) {
      reached.add(target);
      queue.push(target);
    }
  }
}

let removed = 0;
function prune(directory) {
  for (const name of readdirSync(directory)) {
    const path = join(directory, name);
    if (statSync(path).isDirectory()) {
      prune(path);
      if (readdirSync(path).length === 0) rmSync(path, { recursive: true });
    } else if (!reached.has(path)) {
      rmSync(path);
      removed++;
    }
  }
}
prune(types);
console.log(`declarations: ${reached.size} kept (reached from embed/index.d.ts), ${removed} removed`);
