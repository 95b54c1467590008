// The levels shipped in public/levels/, in the order they are played. The page fetches `/${file}`,
// and `file` is also how a LevelError names the level, so the two can never disagree.

export interface BundledLevel {
  /** Relative to public/ (and so to the site's root): "levels/level1.txt". */
  file: string;
}

export const BUNDLED_LEVELS: readonly BundledLevel[] = Object.freeze([
  { file: 'levels/level1.txt' },
  { file: 'levels/level2.txt' },
  { file: 'levels/level3.txt' },
]);
