// The library entry, for embedding Ghostlight in another page or building on its engine.

export { mountGhostlight, type GhostlightInstance, type GhostlightOptions } from './app/mount';
export type { Instruments, PixelReadback, SurfaceProbeReadback, ShadingInputsReadback } from './app/instruments';
export { createGhostlightWorld, type GhostlightWorld } from './ecs/world';
export { PIPELINE, SIMULATION, DRAW, runFrame, redraw } from './ecs/pipeline';
export * from './ecs/entities';
export type { IsolationReport } from './ecs/isolation';
export type { SceneDescription, EntityDescription, CameraDescription } from './scene/description';
export { spawnScene } from './scene/spawn';
export { roomScene, PLAYER_LIGHT } from './scene/room';
export { shade, toDisplayByte, type ShadingInput, type ReferenceLight, type ReferenceMaterial } from './lighting/model';
export { GhostlightInputError } from './lighting/validate';
export { MAX_LIGHT_COUNT } from './lighting/limits';
export { mountGame, type GameHandle, type GameOptions, type GameReadout } from './app/game';
export { BUNDLED_LEVELS } from './game/bundledLevels';
export { parseLevel, LevelError, type Level } from './game/level';
export { QUALITY_PRESETS, type QualityName, type RenderQuality } from './app/quality';
