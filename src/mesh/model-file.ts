import type { MeshData } from './mesh.ts';

/**
 * The lab's model files (public/models/<name>.bin, written by `npm run models`), little-endian:
 *
 *   bytes 0..3    "SLM1" (ASCII)
 *   bytes 4..7    uint32 V, the number of vertices
 *   bytes 8..11   uint32 T, the number of triangles
 *   then          float32 × 3V  positions x, y, z (welded; fitted in the unit sphere)
 *   then          uint32  × 3T  vertex indices, counter-clockwise seen from outside
 *
 * No normals are stored: the lab computes them (facet and averaged, src/mesh/normals.ts).
 */
export const MODEL_MAGIC = 'SLM1';

export function encodeModel(m: MeshData): Uint8Array {
  const v = m.positions.length / 3, t = m.indices.length / 3;
  const buf = new ArrayBuffer(12 + 12 * v + 12 * t);
  const dv = new DataView(buf);
  for (let i = 0; i < 4; i++) dv.setUint8(i, MODEL_MAGIC.charCodeAt(i));
  dv.setUint32(4, v, true);
  dv.setUint32(8, t, true);
  let o = 12;
  for (let i = 0; i < 3 * v; i++, o += 4) dv.setFloat32(o, m.positions[i]!, true);
  for (let i = 0; i < 3 * t; i++, o += 4) dv.setUint32(o, m.indices[i]!, true);
  return new Uint8Array(buf);
}

/** Read a model file; throws an Error in words when the bytes are not one. */
export function decodeModel(bytes: ArrayBuffer | Uint8Array): MeshData {
  const u8 = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const dv = new DataView(u8.buffer, u8.byteOffset, u8.byteLength);
  if (u8.byteLength < 12 || String.fromCharCode(u8[0]!, u8[1]!, u8[2]!, u8[3]!) !== MODEL_MAGIC) throw new Error('not a Shading Lab model file (no SLM1 header)');
  const v = dv.getUint32(4, true), t = dv.getUint32(8, true);
  if (u8.byteLength !== 12 + 12 * v + 12 * t) throw new Error(`model file is ${u8.byteLength} bytes, its header says ${12 + 12 * v + 12 * t}`);
  const positions = new Float64Array(3 * v);
  let o = 12;
  for (let i = 0; i < 3 * v; i++, o += 4) positions[i] = dv.getFloat32(o, true);
  const indices = new Uint32Array(3 * t);
  for (let i = 0; i < 3 * t; i++, o += 4) {
    const k = dv.getUint32(o, true);
    if (k >= v) throw new Error(`index ${k} of triangle ${Math.floor(i / 3)} is beyond the ${v} vertices`);
    indices[i] = k;
  }
  return { positions, normals: new Float64Array(3 * v), indices };
}
