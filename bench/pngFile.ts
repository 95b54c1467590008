// Writes a frame read back with gl.readPixels (bottom row first) as an 8-bit RGB PNG, top row
// first, so that a benchmark's frames can be looked at. Node's zlib only: no dependency for it.

import { writeFileSync } from 'node:fs';
import { deflateSync } from 'node:zlib';
import type { PixelFrame } from './pages/threeDriver';

const CRC_TABLE = Uint32Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (const byte of bytes) c = CRC_TABLE[(c ^ byte) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type: string, data: Uint8Array): Buffer {
  const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
  const out = Buffer.alloc(body.length + 8);
  out.writeUInt32BE(data.length, 0);
  body.copy(out, 4);
  out.writeUInt32BE(crc32(body), body.length + 4);
  return out;
}

/** The PNG file's bytes for the frame (alpha dropped: the canvases are opaque). */
export function encodePng(frame: Pick<PixelFrame, 'width' | 'height'> & { rgba: ArrayLike<number> }): Buffer {
  const { width, height, rgba } = frame;
  const raw = Buffer.alloc((width * 3 + 1) * height);
  for (let y = 0; y < height; y++) {
    const row = height - 1 - y;
    const at = y * (width * 3 + 1);
    raw[at] = 0; // filter: none
    for (let x = 0; x < width; x++) {
      for (let c = 0; c < 3; c++) raw[at + 1 + x * 3 + c] = rgba[(row * width + x) * 4 + c]!;
    }
  }
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 2, 0, 0, 0], 8); // 8 bits, RGB, deflate, no filter method, no interlace
  const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  return Buffer.concat([signature, chunk('IHDR', header), chunk('IDAT', deflateSync(raw)), chunk('IEND', new Uint8Array(0))]);
}

export function writePng(path: string, frame: Parameters<typeof encodePng>[0]): void {
  writeFileSync(path, encodePng(frame));
}
