// The embedding library: `vite build -c vite.lib.config.ts` → dist/lib/ghostlight.js, one ES module
// that a page loads with <script type="module"> and no bundler. Declarations come from
// tsconfig.lib.json, not from here.
import { defineConfig } from 'vite';
import { bundledLevelsPlugin } from './build/bundledLevelsPlugin.ts';

export default defineConfig({
  plugins: [bundledLevelsPlugin()],
  // public/ belongs to the app build; copying it into dist/lib would ship the levels twice.
  publicDir: false,
  define: {
    // Vite replaces import.meta.env in library mode but leaves process.env alone for a consumer's
    // bundler; without one (a plain <script type="module">) `process` does not exist and a
    // dependency reading it would throw at load.
    'process.env.NODE_ENV': JSON.stringify('production'),
  },
  build: {
    target: 'es2022',
    outDir: 'dist/lib',
    // Only dist/lib: the app build owns the rest of dist/, and the declarations are written
    // into dist/lib/types after this build.
    emptyOutDir: true,
    sourcemap: true,
    // Shader sources and any other asset must travel inside the one file, never beside it.
    assetsInlineLimit: Number.MAX_SAFE_INTEGER,
    lib: {
      entry: 'src/embed/index.ts',
      formats: ['es'],
      fileName: () => 'ghostlight.js',
    },
    rolldownOptions: {
      // No `external`: bitecs and gl-matrix are bundled in, so the file runs without an import map.
      output: {
        // A dynamic import would become a second file the embedder has to host next to this one.
        codeSplitting: false,
      },
    },
  },
});
