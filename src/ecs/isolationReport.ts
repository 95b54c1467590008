// What the world reports of an entity it isolated for a bad value (isolation.ts), and its default
// handling: kept apart from the isolation itself, which needs the world that holds these.

export interface IsolationReport {
  readonly entity: number;
  /** The entity's name, if it has one. */
  readonly name: string | undefined;
  /** The component whose value was refused ("Transformation", "Light", ...). */
  readonly component: string;
  /** The field within it, down to the element where one is to blame ("position[1]", "attenuation"). */
  readonly field: string;
  /** The value refused, copied as it was (a number, or the numbers of a vector). */
  readonly value: unknown;
  /** The frame it was found in (world.time.frame). */
  readonly frame: number;
  /** What was wrong, what would be right, and what was done: one line for a console or a log. */
  readonly message: string;
}

/** The default onIsolated: the report's message as a console warning. */
export function warnIsolated(report: IsolationReport): void {
  console.warn(report.message);
}
