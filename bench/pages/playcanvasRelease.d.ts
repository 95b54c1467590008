// The PlayCanvas release build imported by path (bench/pages/playcanvas.ts says why) has the
// package's own types.
declare module 'playcanvas/build/playcanvas.mjs' {
  export * from 'playcanvas';
}
