// The library's public entry (dist/lib/ghostlight.js and its declarations). Only what an embedding
// page needs is exported here, so that the engine's internals can change without breaking embedders.

export { mount } from './mount.js';
export { defineGhostlightGame, GhostlightGameElement } from './element.js';
export type * from './api.js';

export { QUALITY_NAMES, QUALITY_PRESETS, type QualityName } from '../settings/quality.js';
export { BUNDLED_LEVELS } from '../maze/bundledLevels.js';
export { parseLevel, LevelError } from '../maze/level.js';
export { GhostlightInputError } from '../core/errors.js';
