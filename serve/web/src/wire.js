// Bulk answers of the API: "RMB1", a u32 header length, a JSON header, then little-endian
// arrays at the offsets the header lists (docs/api.md, "Bulk answers").

const TYPES = { f32: Float32Array, u32: Uint32Array, u8: Uint8Array, u64: BigUint64Array };

export function decodeWire(buf) {
  const dv = new DataView(buf);
  const magic = String.fromCharCode(dv.getUint8(0), dv.getUint8(1), dv.getUint8(2), dv.getUint8(3));
  if (magic !== 'RMB1') throw new Error(`not a raymap bulk answer (starts with ${JSON.stringify(magic)})`);
  const h = dv.getUint32(4, true);
  const meta = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 8, h)));
  const base = 8 + h;
  const arrays = {};
  for (const a of meta.arrays) {
    const T = TYPES[a.type];
    if (!T) throw new Error(`unknown array type ${a.type}`);
    arrays[a.name] = new T(buf, base + a.offset, a.length);
  }
  return { meta, arrays };
}
