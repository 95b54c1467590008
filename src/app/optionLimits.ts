// The limits of the options a game is mounted with, and the checks that hold a value to them: the
// one place they are written. The renderer's mount (mount.ts), the embedding API's options and
// attributes (embed/options.ts) and the page's URL flags (urlOptions.ts) all check against these.

import { UINT32_MAX } from '../lighting/limits.js';

/** Seeds are what the seeded generator takes: whole numbers from 0 to MAX_SEED. */
export const MAX_SEED = UINT32_MAX;
/** The cap on the drawing buffer's device pixel ratio lies from MIN_ to MAX_PIXEL_RATIO_CAP. */
export const MIN_PIXEL_RATIO_CAP = 0.25;
export const MAX_PIXEL_RATIO_CAP = 8;
export const DEFAULT_PIXEL_RATIO_CAP = 2;
/** Seconds per deterministic frame lie in (0, MAX_FIXED_STEP]. */
export const MAX_FIXED_STEP = 1;
export const DEFAULT_FIXED_STEP = 1 / 60;
/** A fixed drawing buffer is 1 to MAX_CANVAS_SIDE pixels wide and high. */
export const MAX_CANVAS_SIDE = 8192;

/** The longest accessible name a page may give a game. */
export const MAX_LABEL_LENGTH = 200;

export const isSeed = (value: unknown): value is number =>
  typeof value === 'number' && Number.isInteger(value) && value >= 0 && value <= MAX_SEED;
export const isPixelRatioCap = (value: unknown): value is number =>
  typeof value === 'number' && value >= MIN_PIXEL_RATIO_CAP && value <= MAX_PIXEL_RATIO_CAP;
export const isFixedStep = (value: unknown): value is number => typeof value === 'number' && value > 0 && value <= MAX_FIXED_STEP;
export const isCanvasSide = (value: unknown): value is number =>
  typeof value === 'number' && Number.isInteger(value) && value >= 1 && value <= MAX_CANVAS_SIDE;
export const isLabel = (value: unknown): value is string => typeof value === 'string' && value.trim() !== '' && value.length <= MAX_LABEL_LENGTH;

/** What each check expects, as the messages of every caller say it. */
export const EXPECTED = {
  seed: `a whole number from 0 to ${MAX_SEED}`,
  pixelRatioCap: `a number from ${MIN_PIXEL_RATIO_CAP} to ${MAX_PIXEL_RATIO_CAP}`,
  fixedStep: `seconds in (0, ${MAX_FIXED_STEP}]`,
  canvasSide: `whole pixels from 1 to ${MAX_CANVAS_SIDE}`,
  canvasSize: `WIDTHxHEIGHT in pixels (1 to ${MAX_CANVAS_SIDE} each)`,
  label: `the game's accessible name: text of 1 to ${MAX_LABEL_LENGTH} characters, not only spaces`,
} as const;
