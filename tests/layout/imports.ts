// The import graph of src/, read from the source text: every static import and export-from, side-
// effect import and dynamic import(), type-only ones included, each resolved to the file it names.
// Not a test file itself; tests/layout/layers.test.ts holds the graph to the layout's rules.

import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

export const SRC = resolve(dirname(new URL(import.meta.url).pathname), '../../src');

export interface ImportEdge {
  /** Both paths relative to src/, with their extension ("maze/state.ts"). */
  from: string;
  to: string;
  /** The specifier as written, and its line, for the failure message. */
  specifier: string;
  line: number;
}

// `import x from '…'`, `import type { x } from '…'`, `export { x } from '…'`, `export * from '…'`,
// `import '…'` and `import('…')`; the quote is captured so the specifier's end is found.
const IMPORT = /(?:^|[^\w$.])(?:import|export)\s*(?:type\s+)?(?:[\w$*{}\s,]+?\s+from\s+|\(\s*)?(['"])([^'"\n]+)\1/g;

export function sourceFiles(directory = SRC): string[] {
  const files: string[] = [];
  for (const entry of readdirSync(directory)) {
    const path = join(directory, entry);
    if (statSync(path).isDirectory()) files.push(...sourceFiles(path));
    else if (path.endsWith('.ts')) files.push(relative(SRC, path));
  }
  return files.sort();
}

/** The file a relative specifier names, or null for a package or a non-TypeScript asset (?raw). */
function resolveSpecifier(from: string, specifier: string): string | null {
  if (!specifier.startsWith('.')) return null;
  const bare = specifier.replace(/\?.*$/, '');
  const base = join(dirname(from), bare);
  // './x.js' names x.ts, as TypeScript resolves it.
  const candidates = bare.endsWith('.js') ? [`${base.slice(0, -'.js'.length)}.ts`] : [base, `${base}.ts`, join(base, 'index.ts')];
  for (const candidate of candidates) {
    if (candidate.endsWith('.ts') && existsSync(join(SRC, candidate)) && statSync(join(SRC, candidate)).isFile()) return candidate;
  }
  if (/\.(glsl|txt|css)$/.test(bare)) return null;
  throw new Error(`src/${from}: import '${specifier}' names no file`);
}

/** Comments cut out (kept as blank space, so line numbers stay right): an import in a comment is none. */
function withoutComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (comment) => comment.replace(/[^\n]/g, ' '));
}

export function importGraph(files = sourceFiles()): ImportEdge[] {
  const edges: ImportEdge[] = [];
  for (const from of files) {
    const text = withoutComments(readFileSync(join(SRC, from), 'utf8'));
    for (const match of text.matchAll(IMPORT)) {
      const specifier = match[2]!;
      const to = resolveSpecifier(from, specifier);
      if (to === null) continue;
      edges.push({ from, to, specifier, line: text.slice(0, match.index).split('\n').length });
    }
  }
  return edges;
}

/** Every cycle of files that import each other (Tarjan's strongly connected components of two or more, or a file importing itself). */
export function importCycles(edges: readonly ImportEdge[]): string[][] {
  const next = new Map<string, string[]>();
  for (const { from, to } of edges) next.set(from, [...(next.get(from) ?? []), to]);
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const cycles: string[][] = [];
  let counter = 0;
  const visit = (file: string): void => {
    index.set(file, counter);
    low.set(file, counter++);
    stack.push(file);
    onStack.add(file);
    for (const to of next.get(file) ?? []) {
      if (!index.has(to)) {
        visit(to);
        low.set(file, Math.min(low.get(file)!, low.get(to)!));
      } else if (onStack.has(to)) {
        low.set(file, Math.min(low.get(file)!, index.get(to)!));
      }
    }
    if (low.get(file) === index.get(file)) {
      const component: string[] = [];
      let member: string;
      do {
        member = stack.pop()!;
        onStack.delete(member);
        component.push(member);
      } while (member !== file);
      if (component.length > 1 || (next.get(file) ?? []).includes(file)) cycles.push(component.sort());
    }
  };
  for (const file of [...new Set(edges.flatMap(({ from, to }) => [from, to]))].sort()) if (!index.has(file)) visit(file);
  return cycles;
}
