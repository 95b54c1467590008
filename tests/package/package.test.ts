// The package as an embedder gets it: `npm pack` (which builds the library first), installed from
// the tarball into a fresh project with no network, then imported in Node, bundled by Vite and
// type-checked under moduleResolution nodenext and bundler, with the declarations checked too.

import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const BIN = join(ROOT, 'node_modules/.bin');

interface PackedFile {
  path: string;
  size: number;
}

function run(command: string, args: string[], cwd: string): string {
  try {
    return execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (error) {
    const failed = error as { stdout?: string; stderr?: string; message: string };
    throw new Error(`${command} ${args.join(' ')} (in ${cwd}) failed:\n${failed.stdout ?? ''}${failed.stderr ?? failed.message}`);
  }
}

// What a page author writes against the package: the handle, its events, the element and its types.
const CONSUMER_TS = `import { defineGhostlightGame, mount, QUALITY_NAMES, type GhostlightGame, type QualityName } from 'ghostlight';

const quality: QualityName = QUALITY_NAMES[0];
const game: GhostlightGame = mount(document.createElement('div'), { level: 'level1', seed: 7, quality });
const off: () => void = game.on('score', ({ score }) => console.log(score + 1));
off();
const element = document.createElement('ghostlight-game');
element.addEventListener('game-over', (event) => console.log(event.detail.score));
defineGhostlightGame();
`;

function tsconfig(moduleResolution: 'nodenext' | 'bundler'): string {
  return JSON.stringify({
    compilerOptions: {
      target: 'ES2022',
      module: moduleResolution === 'nodenext' ? 'nodenext' : 'esnext',
      moduleResolution,
      lib: ['ES2022', 'DOM', 'DOM.Iterable'],
      types: [],
      strict: true,
      // The package's own declarations are what is under test.
      skipLibCheck: false,
      noEmit: true,
    },
    files: ['consumer.ts'],
  });
}

describe('the npm package, installed into a fresh project', { timeout: 240_000 }, () => {
  let files: PackedFile[] = [];
  let project = '';

  beforeAll(() => {
    const work = mkdtempSync(join(tmpdir(), 'ghostlight-package-'));
    // prepack builds the library first; its build log comes before npm's JSON on stdout.
    const output = run('npm', ['pack', '--json', '--pack-destination', work], ROOT);
    const packed = JSON.parse(output.slice(output.lastIndexOf('\n[\n') + 1)) as { filename: string; files: PackedFile[] }[];
    files = packed[0]!.files;
    project = join(work, 'consumer');
    mkdirSync(project);
    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
    // --offline: only npm's cache answers (the package's own dependencies are there after npm ci).
    run('npm', ['install', '--offline', '--no-audit', '--no-fund', join(work, packed[0]!.filename)], project);
  }, 240_000);

  it('holds the built library and its declarations, and nothing else', () => {
    const paths = files.map((file) => file.path).sort();
    console.log(`tarball: ${paths.length} files, ${files.reduce((sum, file) => sum + file.size, 0)} bytes unpacked: ${paths.filter((path) => !path.startsWith('dist/lib/types/')).join(', ')} and ${paths.filter((path) => path.startsWith('dist/lib/types/')).length} declaration files`);
    expect(paths).toContain('dist/lib/ghostlight.js');
    expect(paths).toContain('dist/lib/types/embed/index.d.ts');
    const unexpected = paths.filter((path) => !['package.json', 'README.md', 'dist/lib/ghostlight.js', 'dist/lib/ghostlight.js.map'].includes(path)
      && !(path.startsWith('dist/lib/types/') && path.endsWith('.d.ts')));
    expect(unexpected).toEqual([]);
    // Only the API's types: none of the engine's world, lighting or scene internals, which its
    // declarations never import (the type checks below fail if one that is imported is missing).
    const declarations = paths.filter((path) => path.startsWith('dist/lib/types/'));
    expect(declarations.filter((path) => /^dist\/lib\/types\/(ecs|lighting|scene|testing)\//.test(path))).toEqual([]);
    expect(declarations.length).toBeLessThan(30);
    const installed = readdirSync(join(project, 'node_modules/ghostlight')).sort();
    expect(installed).toEqual(['README.md', 'dist', 'package.json']);
  });

  it('imports in Node: the entry loads without a DOM and exports the API', () => {
    const exported = run('node', ['--input-type=module', '-e', "const m = await import('ghostlight'); console.log(Object.keys(m).sort().join(','))"], project).trim();
    expect(exported.split(',')).toEqual(expect.arrayContaining(['mount', 'defineGhostlightGame', 'GhostlightGameElement', 'QUALITY_PRESETS', 'parseLevel', 'GhostlightInputError']));
  });

  it('builds with Vite from a plain JavaScript page that imports it by name', () => {
    writeFileSync(join(project, 'index.html'), '<!doctype html><div id="game"></div><script type="module" src="./main.js"></script>\n');
    writeFileSync(join(project, 'main.js'), "import { mount } from 'ghostlight';\nmount(document.querySelector('#game'), { level: 'level1' });\n");
    run(join(BIN, 'vite'), ['build', '--logLevel', 'error', '--outDir', 'built'], project);
    const built = readdirSync(join(project, 'built/assets')).filter((file) => file.endsWith('.js'));
    expect(built).toHaveLength(1);
    // The game came along: its shaders are in the bundle.
    expect(readFileSync(join(project, 'built/assets', built[0]!), 'utf8')).toContain('#version 300 es');
  });

  for (const moduleResolution of ['nodenext', 'bundler'] as const) {
    it(`type-checks a consumer, declarations included, under moduleResolution ${moduleResolution}`, () => {
      writeFileSync(join(project, 'consumer.ts'), CONSUMER_TS);
      writeFileSync(join(project, `tsconfig.${moduleResolution}.json`), tsconfig(moduleResolution));
      run(join(BIN, 'tsc'), ['-p', `tsconfig.${moduleResolution}.json`], project);
    });
  }

  it('the type check can fail: a wrong option type is reported', () => {
    writeFileSync(join(project, 'consumer.ts'), `${CONSUMER_TS}mount(document.body, { seed: 'seven' });\n`);
    writeFileSync(join(project, 'tsconfig.nodenext.json'), tsconfig('nodenext'));
    expect(() => run(join(BIN, 'tsc'), ['-p', 'tsconfig.nodenext.json'], project)).toThrow(/consumer\.ts\(10,\d+\): error TS2322: Type 'string' is not assignable to type 'number'/);
  });
});
