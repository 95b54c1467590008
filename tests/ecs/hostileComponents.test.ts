// Fuzzes every public setter of src/ecs/entities.ts with hostile values (fast-check): NaN, ±Infinity,
// -0, negative, huge (1e308) and tiny numbers, values just past each limit, wrong types, wrong
// lengths, arrays with holes, typed arrays, missing and hostile entity ids. Every call either
// succeeds, storing exactly what it was given (as float32 holds it) and passing the frame's own
// check (an accepted value never gets its entity isolated), or throws a GhostlightInputError whose
// message names the entity, the field and what would be right, with every component of the world
// exactly as it was.

import { getAllEntities, hasComponent, removeEntity } from 'bitecs';
import fc from 'fast-check';
import { quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  createNamedEntity, setCamera, setCollider, setEmissive, setGhost, setLight, setMaterial, setMesh, setPlayer, setStaticCollider,
  setSteering, setTransformation, setVelocity,
} from '../../src/ecs/entities';
import { cameraSystem } from '../../src/ecs/systems/cameras';
import { isolateBadValuesSystem } from '../../src/ecs/systems/isolateBadValues';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { FLOAT32_MAX, UINT32_MAX } from '../../src/lighting/limits';
import { GhostlightInputError } from '../../src/core/errors';
import { spawnScene } from '../../src/scene/spawn';
import { fullEntity } from './helpers';

/** Runs per setter: each builds a world, so this is what keeps the file to a few seconds. */
const RUNS = 300;

interface Fixture {
  world: GhostlightWorld;
  /** Has every component, so a setter overwrites values rather than adding them. */
  target: number;
  /** Has every component too; no call on the target may touch it. */
  bystander: number;
  /** The active camera (the scene's free camera), for setCamera. */
  camera: number;
  /** An id that was an entity and was removed. */
  removed: number;
}

function fixture(): Fixture {
  const world = createGhostlightWorld({ seed: 1 });
  // Reports are read from world.isolated; the default console warning would only be noise here.
  world.onIsolated = () => {};
  spawnScene(world, { camera: { position: [0, 2, 8], lookAt: [0, 0, 0] }, entities: [] });
  const target = fullEntity(world, 'target');
  const bystander = fullEntity(world, 'bystander');
  const removed = createNamedEntity(world, 'removed');
  removeEntity(world, removed);
  return { world, target, bystander, camera: world.cameras.free, removed };
}

function copyValue(value: unknown): unknown {
  return ArrayBuffer.isView(value) ? Array.from(value as Float32Array) : Array.isArray(value) ? [...value] : value;
}

/**
 * Everything the world holds, copied: its entities, which components each has and every value of
 * every store (keyed "eid Component.field"), how many slots each store has written (a write for
 * an entity that does not exist shows there), the meshes, the cameras and the isolation reports.
 */
function worldState(world: GhostlightWorld): Record<string, unknown> {
  const entities = Array.from(getAllEntities(world)).sort((a, b) => a - b);
  const state: Record<string, unknown> = {
    entities,
    meshes: world.meshes.geometries.length,
    cameras: { ...world.cameras },
    isolated: world.isolated.length,
  };
  for (const [name, store] of Object.entries(world.components)) {
    const fields: Array<[string, unknown[]]> = Array.isArray(store) ? [['', store]] : Object.entries(store as Record<string, unknown[]>);
    for (const [field, values] of fields) {
      const key = field ? `${name}.${field}` : name;
      state[`slots of ${key}`] = Object.keys(values).length;
      for (const eid of entities) state[`${eid} ${key}`] = copyValue(values[eid]);
    }
    for (const eid of entities) state[`${eid} has ${name}`] = hasComponent(world, eid, store);
  }
  return state;
}

/** Only the entries of one entity. */
function entityState(state: Record<string, unknown>, eid: number): Record<string, unknown> {
  return Object.fromEntries(Object.entries(state).filter(([key]) => key.startsWith(`${eid} `)));
}

const f32 = (values: ArrayLike<number>): number[] => Array.from(new Float32Array(Array.from(values)));

// --- Hostile values ---------------------------------------------------------------------------

/** Numbers at and just past every limit the API has, and the classic troublemakers. */
const SPECIAL_NUMBERS = [
  Number.NaN, Infinity, -Infinity, -0, 0, 1, -1, 0.5, 2, 3.7, 1e308, -1e308, 1e39, -1e39, FLOAT32_MAX, -FLOAT32_MAX,
  3.4028235677973362e38, 1e12, -1e12, 1e12 * (1 + 2 ** -52), 1.0000001e12, 1e20, -1e20, 1e21, 5e-324, 1e-45, 1e-300, 1e-6, 9.99e-7, 1e6, 1.000001e6, UINT32_MAX,
  UINT32_MAX + 1, 1, 179, 179.0001, 0.9999, 2 ** 53,
];
const hostileNumber = fc.oneof(fc.constantFrom(...SPECIAL_NUMBERS), fc.double(), fc.integer({ min: -10, max: 10 }));
const wrongType = fc.oneof(
  fc.string({ maxLength: 4 }),
  fc.boolean(),
  fc.constant(null),
  fc.constant(undefined),
  fc.bigInt({ min: -5n, max: 5n }),
  fc.constant(Symbol('hostile')),
  fc.object({ maxDepth: 1 }),
  fc.constant(() => 1),
  fc.constant(new Date(0)),
);
const hostileScalar = fc.oneof({ weight: 4, arbitrary: hostileNumber }, { weight: 1, arbitrary: wrongType });
/** Anything at all in place of a whole argument. */
const hostileAny = fc.oneof(hostileScalar, fc.array(hostileScalar, { maxLength: 4 }), fc.anything());

/** Mostly an ordinary number from `good`, now and then a hostile one. */
const number = (good: fc.Arbitrary<number>): fc.Arbitrary<unknown> => fc.oneof({ weight: 3, arbitrary: good }, { weight: 1, arbitrary: hostileScalar });

/** Three numbers, mostly; or the wrong length, holes, typed arrays of any floats, not an array at all. */
function vec3Of(good: fc.Arbitrary<number>): fc.Arbitrary<unknown> {
  const element = number(good);
  return fc.oneof(
    { weight: 8, arbitrary: fc.tuple(element, element, element) },
    { weight: 1, arbitrary: fc.array(element, { maxLength: 5 }) },
    { weight: 1, arbitrary: fc.sparseArray(element, { maxLength: 4 }) },
    { weight: 1, arbitrary: fc.float32Array({ minLength: 3, maxLength: 3 }) },
    { weight: 1, arbitrary: fc.float64Array({ minLength: 2, maxLength: 4 }) },
    { weight: 1, arbitrary: hostileScalar },
  );
}

/** A field that may be left out, given as undefined, or set. */
const optional = <T>(value: fc.Arbitrary<T>): fc.Arbitrary<T | undefined> => fc.option(value, { nil: undefined, freq: 3 });

/** A values object, mostly; sometimes anything else in its place. */
const valuesOr = <T>(values: fc.Arbitrary<T>): fc.Arbitrary<unknown> => fc.oneof({ weight: 9, arbitrary: values }, { weight: 1, arbitrary: hostileAny });

const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
const angle = fc.double({ min: -720, max: 720, noNaN: true });
const scaleFactor = fc.double({ min: 0.01, max: 10, noNaN: true });
const channel = fc.double({ min: 0, max: 2, noNaN: true });
const size = fc.double({ min: 0.01, max: 50, noNaN: true });
const attenuationTerm = fc.oneof(fc.constantFrom(0, 0.1, 0.25, 1, 3), fc.double({ min: 0, max: 2, noNaN: true }));

/** An entity id: mostly the fixture's target, sometimes one that is no entity of this world. */
type EntityChoice = 'target' | 'removed' | { hostile: unknown };
const entityChoice: fc.Arbitrary<EntityChoice> = fc.oneof(
  { weight: 12, arbitrary: fc.constant('target' as const) },
  { weight: 1, arbitrary: fc.constant('removed' as const) },
  { weight: 1, arbitrary: fc.constantFrom(Number.NaN, -1, 1.5, 1e9, '0', null).map((hostile) => ({ hostile })) },
);

// --- The setters --------------------------------------------------------------------------------

interface SetterCase {
  name: string;
  /** The arguments after (world, eid). */
  args: fc.Arbitrary<unknown[]>;
  /** setCamera is tried on the active camera, so that the camera's own check judges what it stored. */
  on?: 'camera';
  call(world: GhostlightWorld, eid: number, args: unknown[]): void;
  /** What an accepted call stored, as worldState keys of the entity without the "eid " prefix. */
  stored(args: unknown[], world: GhostlightWorld): Record<string, unknown>;
}

type Values = Record<string, unknown>;
const asValues = (value: unknown): Values => value as Values;

const CASES: SetterCase[] = [
  {
    name: 'setTransformation',
    args: fc.tuple(valuesOr(fc.record({
      position: vec3Of(coordinate),
      rotation: optional(vec3Of(angle)),
      scale: optional(fc.oneof(number(scaleFactor), vec3Of(scaleFactor))),
    }))),
    call: (w, e, [values]) => setTransformation(w, e, values as never),
    stored([values]) {
      const { position, rotation, scale } = asValues(values);
      const uniform = scale ?? 1;
      const euler = (rotation ?? [0, 0, 0]) as number[];
      return {
        // float64: exactly the numbers given.
        'Transformation.position': Array.from(position as number[]),
        'Transformation.rotation': Array.from(quat.fromEuler(quat.create(), euler[0]!, euler[1]!, euler[2]!)),
        'Transformation.scale': f32(typeof uniform === 'number' ? [uniform, uniform, uniform] : (uniform as number[])),
      };
    },
  },
  {
    name: 'setMaterial',
    args: fc.tuple(valuesOr(fc.record({
      diffuse: vec3Of(channel),
      specular: optional(vec3Of(channel)),
      ambient: optional(vec3Of(channel)),
      shininess: optional(number(fc.integer({ min: 0, max: 256 }))),
    }))),
    call: (w, e, [values]) => setMaterial(w, e, values as never),
    stored([values]) {
      const { diffuse, specular, ambient, shininess } = asValues(values);
      return {
        'ObjectMaterial.diffuse': f32(diffuse as number[]),
        'ObjectMaterial.specular': f32((specular ?? [0, 0, 0]) as number[]),
        'ObjectMaterial.ambient': f32((ambient ?? diffuse) as number[]),
        'ObjectMaterial.shininess': shininess ?? 1,
      };
    },
  },
  {
    name: 'setLight',
    args: fc.tuple(valuesOr(fc.record({
      color: vec3Of(channel),
      attenuation: optional(vec3Of(attenuationTerm)),
      enabled: optional(fc.oneof({ weight: 4, arbitrary: fc.boolean() }, { weight: 1, arbitrary: hostileScalar })),
    }))),
    call: (w, e, [values]) => setLight(w, e, values as never),
    stored([values]) {
      const { color, attenuation, enabled } = asValues(values);
      return {
        'Light.color': f32(color as number[]),
        'Light.attenuation': f32((attenuation ?? [0, 0, 1]) as number[]),
        'Light.enabled': enabled ?? true,
      };
    },
  },
  {
    name: 'setEmissive',
    args: fc.tuple(vec3Of(channel)),
    call: (w, e, [color]) => setEmissive(w, e, color as never),
    stored: ([color]) => ({ 'Emissive.color': f32(color as number[]) }),
  },
  {
    name: 'setMesh',
    args: fc.tuple(number(fc.integer({ min: 0, max: 3 }))),
    call: (w, e, [mesh]) => setMesh(w, e, mesh as number),
    stored: ([mesh]) => ({ 'MeshRef.mesh': mesh, 'has MeshRef': true, 'has TransformationMatrix': true }),
  },
  {
    name: 'setVelocity',
    args: fc.tuple(vec3Of(coordinate)),
    call: (w, e, [velocity]) => setVelocity(w, e, velocity as never),
    stored: ([velocity]) => ({ 'Velocity.linear': f32(velocity as number[]) }),
  },
  {
    name: 'setSteering',
    args: fc.tuple(number(size)),
    call: (w, e, [responsiveness]) => setSteering(w, e, responsiveness as number),
    stored: ([responsiveness]) => ({ 'Steering.responsiveness': responsiveness }),
  },
  {
    name: 'setCollider',
    args: fc.tuple(number(size), fc.oneof({ weight: 4, arbitrary: fc.boolean() }, { weight: 1, arbitrary: hostileScalar })),
    call: (w, e, [radius, bounce]) => setCollider(w, e, radius as number, bounce as boolean),
    stored: ([radius, bounce]) => ({ 'Collider.radius': radius, 'Collider.bounce': bounce }),
  },
  {
    name: 'setStaticCollider',
    args: fc.tuple(vec3Of(size)),
    call: (w, e, [half]) => setStaticCollider(w, e, half as never),
    stored: ([half]) => ({ 'StaticCollider.halfExtents': f32(half as number[]) }),
  },
  {
    name: 'setPlayer',
    args: fc.tuple(number(size)),
    call: (w, e, [speed]) => setPlayer(w, e, speed as number),
    stored: ([speed]) => ({ 'Player.speed': speed }),
  },
  {
    name: 'setGhost',
    args: fc.constant([]),
    call: (w, e) => setGhost(w, e),
    stored: () => ({ 'has Ghost': true }),
  },
  {
    name: 'setCamera',
    on: 'camera',
    args: fc.tuple(valuesOr(fc.record({
      fovY: optional(number(fc.double({ min: 1, max: 179, noNaN: true }))),
      near: optional(number(fc.double({ min: 0.001, max: 1, noNaN: true }))),
      far: optional(number(fc.double({ min: 1.5, max: 1000, noNaN: true }))),
    }))),
    call: (w, e, [values]) => setCamera(w, e, values as never),
    stored([values]) {
      const { fovY, near, far } = asValues(values);
      return { 'Camera.fovY': (((fovY ?? 60) as number) * Math.PI) / 180, 'Camera.near': near ?? 0.05, 'Camera.far': far ?? 200 };
    },
  },
];

function entityOf(f: Fixture, choice: EntityChoice, on?: 'camera'): unknown {
  if (choice === 'target') return on === 'camera' ? f.camera : f.target;
  if (choice === 'removed') return f.removed;
  return choice.hostile;
}

/** What a refusal must say: the entity, the field and what would be right. */
function expectClearRefusal(error: unknown, entity: unknown, f: Fixture): void {
  expect(error).toBeInstanceOf(GhostlightInputError);
  const refusal = error as GhostlightInputError;
  if (entity === f.target || entity === f.camera) {
    const name = entity === f.target ? 'target' : 'camera.free';
    expect(refusal.message).toContain(`of entity ${entity} ("${name}"): `);
  } else {
    expect(refusal.message).toMatch(/of entity .+: no such entity in this world/);
  }
  // setGhost's one refusal is about a missing component, not a field.
  if (refusal.field !== undefined) expect(refusal.message).toContain(`${refusal.field} `);
  expect(refusal.message).toMatch(/expected|must be|beyond float32 \(±|needs a/);
}

describe.each(CASES)('$name with hostile values', (setter) => {
  it('succeeds storing exactly the value given, or refuses it clearly and leaves the world as it was', () => {
    let accepted = 0;
    let refused = 0;
    fc.assert(
      fc.property(entityChoice, setter.args, (choice, args) => {
        const f = fixture();
        // setGhost needs a Light; the target has one, so this refusal shows only with a bad id.
        const entity = entityOf(f, choice, setter.on);
        const before = worldState(f.world);
        let error: unknown;
        try {
          setter.call(f.world, entity as number, args);
        } catch (caught) {
          error = caught;
        }
        const after = worldState(f.world);
        if (error !== undefined) {
          refused++;
          expectClearRefusal(error, entity, f);
          expect(after).toEqual(before);
          return;
        }
        accepted++;
        expect(typeof entity === 'number' && entity === (setter.on === 'camera' ? f.camera : f.target)).toBe(true);
        const eid = entity as number;
        const mine = entityState(after, eid);
        for (const [key, value] of Object.entries(setter.stored(args, f.world))) expect(mine[`${eid} ${key}`], key).toEqual(value);
        // Nothing else in the world moved.
        for (const other of before.entities as number[]) {
          if (other !== eid) expect(entityState(after, other)).toEqual(entityState(before, other));
        }
        // What the API accepts, the frame's own check accepts too: no entity is isolated for it.
        isolateBadValuesSystem(f.world);
        cameraSystem(f.world);
        expect(f.world.isolated.map((report) => report.message)).toEqual([]);
      }),
      { numRuns: RUNS },
    );
    // Both ways were tried, so neither half of the property holds vacuously.
    expect(accepted, 'calls accepted').toBeGreaterThan(RUNS / 20);
    expect(refused, 'calls refused').toBeGreaterThan(RUNS / 20);
  });
});

describe('createNamedEntity with hostile names', () => {
  it('adds an entity with exactly that name, or refuses it clearly and adds none', () => {
    let accepted = 0;
    let refused = 0;
    fc.assert(
      fc.property(fc.oneof(fc.string(), hostileAny), (name) => {
        const f = fixture();
        const before = worldState(f.world);
        let eid: number | undefined;
        let error: unknown;
        try {
          eid = createNamedEntity(f.world, name as string);
        } catch (caught) {
          error = caught;
        }
        if (error !== undefined) {
          refused++;
          expect(error).toBeInstanceOf(GhostlightInputError);
          expect((error as Error).message).toMatch(/^createNamedEntity: name is .*; expected a string/);
          expect(worldState(f.world)).toEqual(before);
          return;
        }
        accepted++;
        expect(f.world.components.Name[eid!]).toBe(name);
        expect((worldState(f.world).entities as number[]).length).toBe((before.entities as number[]).length + 1);
      }),
      { numRuns: RUNS },
    );
    expect(accepted).toBeGreaterThan(RUNS / 20);
    expect(refused).toBeGreaterThan(RUNS / 20);
  });
});
