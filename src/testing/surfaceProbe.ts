// The surface probe's program: the seed's vertex stage with a fragment stage that writes, instead of
// a colour, the interpolated inputs the lit program shades (to_camera, the normal, one to_light) and
// which entity drew the pixel. Only the test instruments build it.

import type { ProgramInterface } from '../render/program.js';
import { composeShader, LIT_VERTEX, type ProgramSource } from '../render/shaderSources.js';
import surfaceProbeFragment from './surfaceProbe.frag.glsl?raw';

export const SURFACE_PROBE_SOURCE: ProgramSource = {
  name: 'surfaceProbe',
  vertex: composeShader('vertex', [LIT_VERTEX]),
  fragment: composeShader('fragment', [{ file: 'src/testing/surfaceProbe.frag.glsl', source: surfaceProbeFragment }]),
};

export const SURFACE_PROBE_INTERFACE: ProgramInterface = {
  uniforms: ['model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'light_index', 'camera_position', 'probe_entity', 'probe_kind', 'probe_slot'],
  blocks: [],
};
