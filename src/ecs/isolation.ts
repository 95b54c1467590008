// Isolation: what happens to an entity whose value goes bad while the world runs (NaN, Infinity,
// a value out of its documented limits, a matrix with no inverse), whether game code wrote it into
// a component directly or a step of the frame computed it. Instead of stopping the world, the one
// entity is tagged Isolated: every query leaves it out from then on, so it is no longer drawn, lit
// or simulated, and its bad value never reaches the GPU. It is reported once, with the field and
// value, through the world's onIsolated hook; the frame goes on with everything else.

import { addComponent, hasComponent } from 'bitecs';
import { describeEntity } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';
import type { IsolationReport } from './isolationReport.js';
import type { GhostlightWorld } from './world.js';

/**
 * The check that explains a refused value: one of validate.ts's checks (where, field, value),
 * which throws a GhostlightInputError naming the field and what would be right (the world is
 * passed too, for a rule that needs it). Module-level functions, passed as they are, so that the
 * frame's checks make no closures.
 */
export type FieldRule = (where: string, field: string, value: unknown, world: GhostlightWorld) => unknown;

export function isIsolated(world: GhostlightWorld, eid: number): boolean {
  return hasComponent(world, eid, world.components.Isolated);
}

/**
 * Isolates `eid` because `component`.`field` holds `value`, which `rule` refuses, and reports it.
 * Only the first call for an entity does anything: queries leave an isolated entity out, so the
 * frame's checks do not meet it again, and a direct second call reports nothing.
 */
export function isolate(world: GhostlightWorld, eid: number, component: string, field: string, value: unknown, rule: FieldRule): void {
  if (isIsolated(world, eid)) return;
  const name = world.components.Name[eid];
  const where = `${component} of ${describeEntity(eid, name)}`;
  const refusal = explain(world, where, field, value, rule);
  const frame = world.time.frame;
  const report: IsolationReport = {
    entity: eid,
    name,
    component,
    field: refusal.field ?? field,
    value: copyValue(refusal.field === undefined ? value : refusal.value),
    frame,
    message: `${refusal.message}. Frame ${frame}: ${describeEntity(eid, name)} is isolated: no longer drawn, lit or simulated; the rest of the world goes on`,
  };
  addComponent(world, eid, world.components.Isolated);
  world.isolated.push(report);
  world.onIsolated(report);
}

/** The rule's own error for the value; a rule that unexpectedly accepts it still gets a message. */
function explain(world: GhostlightWorld, where: string, field: string, value: unknown, rule: FieldRule): GhostlightInputError {
  try {
    rule(where, field, value, world);
  } catch (error) {
    if (error instanceof GhostlightInputError) return error;
    throw error;
  }
  return new GhostlightInputError(`${where}: ${field} was refused by the frame's check, though its rule names no single part of it`, field, value);
}

/** A number as it is; a vector as a plain array of its numbers, so the report does not follow later writes. */
function copyValue(value: unknown): unknown {
  if (Array.isArray(value) || ArrayBuffer.isView(value)) return Array.from(value as ArrayLike<unknown>);
  return value;
}
