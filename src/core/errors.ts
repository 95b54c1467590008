// The error every check of a caller's input throws: what a page catches to tell its own mistakes
// from the engine's failures.

export class GhostlightInputError extends Error {
  override name = 'GhostlightInputError';
  /**
   * The field to blame ("position[1]", "attenuation") and the value it held, where a single field
   * is to blame: what a program reads instead of parsing the message (the isolation reports do).
   */
  readonly field: string | undefined;
  readonly value: unknown;

  constructor(message: string, field?: string, value?: unknown) {
    super(message);
    this.field = field;
    this.value = value;
  }
}
