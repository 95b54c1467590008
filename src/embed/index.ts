// The library's public entry (dist/lib/ghostlight.js and its declarations). Only what an embedding
// page needs is exported here, so that the engine's internals can change without breaking embedders.

export { mount } from './mount';
export { defineGhostlightGame, GhostlightGameElement } from './element';
export type * from './api';

export { QUALITY_NAMES, QUALITY_PRESETS, type QualityName } from '../settings/quality';
export { BUNDLED_LEVELS } from '../maze/bundledLevels';
export { parseLevel, LevelError } from '../maze/level';
export { GhostlightInputError } from '../core/errors';
