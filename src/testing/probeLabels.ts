// What the surface probe writes to say what drew each pixel, shared by the instrument and the
// tests that read it (kept free of GL and shader imports so Node can load it).

/** Entity value the probe writes where nothing was drawn. */
export const PROBE_BACKGROUND = -1;

/** The probe's kind of pixel (the normal's fourth value): background, lit object, emitter. */
export const PROBE_KIND = { background: 0, lit: 1, emitter: 2 } as const;
