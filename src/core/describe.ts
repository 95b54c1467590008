// How an error message shows a value the caller passed: the one describer every check uses. It
// never throws, calls none of the value's methods (no toString, valueOf, toJSON or getter; only a
// Proxy's traps can run, and what they throw is caught), and never grows with the value, so a
// hostile or huge input still gets a short, exact message.

/**
 * Most characters of a string's own text a message quotes: a 60,000-character line is named by
 * its start and its length, so no message grows with its input.
 */
export const MAX_QUOTED_CHARACTERS = 40;

/** Longest description describeValue returns. */
export const MAX_DESCRIBED_LENGTH = 80;

/** Elements of an array a description lists before it says how many there are in all. */
const SHOWN_ELEMENTS = 8;

/**
 * Past what JSON escapes: DEL, the C1 controls, invisible formatting characters, Unicode line
 * breaks, and spaces other than the plain one (a no-break space would look like a space).
 */
const ESCAPED_IN_MESSAGES = /^(?:[\u007f-\u009f\p{Cf}\p{Zl}\p{Zp}]|(?! )\p{Zs})$/u;

/** "\u200b" or "\u{e0001}": a code point as a message writes it when it would not show as itself. */
export function escapeCodePoint(character: string): string {
  const code = character.codePointAt(0)!;
  return code <= 0xffff ? `\\u${code.toString(16).padStart(4, '0')}` : `\\u{${code.toString(16)}}`;
}

/**
 * One code point as a message shows it inside quotes: itself, or an escape when it would not
 * show (or would break the line): JSON's for quotes, backslashes, C0 controls and lone surrogates
 * ("\r", "\ud800"), escapeCodePoint's for ESCAPED_IN_MESSAGES.
 */
export function showCodePoint(character: string): string {
  return ESCAPED_IN_MESSAGES.test(character) ? escapeCodePoint(character) : JSON.stringify(character).slice(1, -1);
}

/**
 * Some of a text, quoted for a message: invisible characters escaped, and cut after
 * MAX_QUOTED_CHARACTERS characters of the quotation (escapes counted as written, never a surrogate
 * pair split), the text's length given when it was cut.
 */
export function quoteText(text: string): string {
  let shown = '';
  let cut = false;
  // Only the start is split into code points (a megabyte string whole would cost more than the
  // check): every character shows as at least as many characters as it has UTF-16 units, so this
  // start always reaches the cut when the text is longer.
  for (const character of Array.from(text.slice(0, MAX_QUOTED_CHARACTERS + 1))) {
    const next = showCodePoint(character);
    if (shown.length + next.length > MAX_QUOTED_CHARACTERS) {
      cut = true;
      break;
    }
    shown += next;
  }
  return cut ? `"${shown}…" (${text.length} characters)` : `"${shown}"`;
}

function describePrimitive(value: unknown): string | null {
  switch (typeof value) {
    case 'string':
      return quoteText(value);
    case 'number':
      return Object.is(value, -0) ? '-0' : String(value);
    case 'boolean':
    case 'undefined':
      return String(value);
    case 'bigint': {
      const digits = value.toString();
      return digits.length > 24 ? `a BigInt of ${digits.length} digits` : `${digits}n (a BigInt)`;
    }
    case 'symbol':
      return `a symbol (${quoteText(value.description ?? '')})`;
    case 'function':
      return 'a function';
  }
  return value === null ? 'null' : null;
}

/** "[1,NaN,3]", "Float32Array [0.5,2]": an array's first elements, each read as data, never by a getter. */
function describeElements(list: ArrayLike<unknown>, kind: string): string {
  const length = list.length;
  const shown: string[] = [];
  for (let i = 0; i < Math.min(length, SHOWN_ELEMENTS); i++) {
    const slot = Object.getOwnPropertyDescriptor(list, i);
    if (!slot) shown.push('<empty>');
    else if (!('value' in slot)) shown.push('a getter');
    else shown.push(describePrimitive(slot.value) ?? (Array.isArray(slot.value) ? 'an array' : 'an object'));
  }
  const text = (count: number): string =>
    `${kind}[${[...shown.slice(0, count), ...(count < length ? [`... (${length} in all)`] : [])].join(',')}]`;
  let count = shown.length;
  while (count > 0 && text(count).length > MAX_DESCRIBED_LENGTH) count--;
  return text(count);
}

/**
 * A value as an error message shows it: numbers as JavaScript writes them (NaN, -Infinity, -0),
 * strings quoted and cut (quoteText), arrays and typed arrays element by element with holes shown,
 * any other object by its kind alone. At most MAX_DESCRIBED_LENGTH characters.
 */
export function describeValue(value: unknown): string {
  const primitive = describePrimitive(value);
  if (primitive !== null) return primitive;
  let isArray: boolean;
  try {
    isArray = Array.isArray(value);
  } catch {
    return 'a revoked Proxy';
  }
  if (ArrayBuffer.isView(value) && !(value instanceof DataView)) {
    return describeElements(value as unknown as ArrayLike<number>, `${Object.prototype.toString.call(value).slice(8, -1)} `);
  }
  if (!isArray) return 'an object';
  try {
    return describeElements(value as unknown[], '');
  } catch {
    // A Proxy of an array whose traps throw.
    return 'an array';
  }
}

/** What the caller's own code threw, for a message: its name and message, cut short; never rethrown. */
export function describeThrown(error: unknown): string {
  try {
    if (error instanceof Error) return `${quoteText(String(error.name)).slice(1, -1)}: ${quoteText(String(error.message))}`;
  } catch {
    // A Proxy or a getter that throws again: described as a value instead.
  }
  return describeValue(error);
}

/** "entity 12 ("ghost-2")": how errors name the thing they are about. */
export function describeEntity(eid: number, name?: string): string {
  return name ? `entity ${eid} ("${name}")` : `entity ${eid}`;
}
