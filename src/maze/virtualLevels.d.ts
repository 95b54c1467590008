// The level files of public/levels/, by "levels/<name>.txt", compiled in by
// build/bundledLevelsPlugin.ts.
declare module 'virtual:ghostlight-levels' {
  const texts: Readonly<Record<string, string>>;
  export default texts;
}
