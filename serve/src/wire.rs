//! Bulk answers (geometry, trajectories) as plain little-endian arrays behind a JSON header:
//!
//! ```text
//! "RMB1"  u32 header length H  header (H bytes of UTF-8 JSON, padded with spaces)  arrays
//! ```
//!
//! The header's `arrays` lists each array's `name`, element `type` (`f32`, `u32`, `u8`,
//! `u64`), `offset` (bytes from the start of the arrays, a multiple of 8) and `length`
//! (elements). A browser views each array in place (`new Float32Array(buf, offset, length)`)
//! and hands it to WebGL as it is; a script reads it with `numpy.frombuffer`. Arrow IPC
//! would need a reader library on both sides for what are four flat arrays.

/// One array of a bulk answer.
#[derive(Debug)]
pub struct Array {
    pub name: &'static str,
    pub kind: &'static str,
    pub length: usize,
    pub bytes: Vec<u8>,
}

impl Array {
    pub fn f32(name: &'static str, v: &[f32]) -> Array {
        Array {
            name,
            kind: "f32",
            length: v.len(),
            bytes: v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        }
    }

    pub fn u32(name: &'static str, v: &[u32]) -> Array {
        Array {
            name,
            kind: "u32",
            length: v.len(),
            bytes: v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        }
    }

    pub fn u64(name: &'static str, v: &[u64]) -> Array {
        Array {
            name,
            kind: "u64",
            length: v.len(),
            bytes: v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        }
    }

    pub fn u8(name: &'static str, v: Vec<u8>) -> Array {
        Array {
            name,
            kind: "u8",
            length: v.len(),
            bytes: v,
        }
    }
}

pub const MAGIC: &[u8; 4] = b"RMB1";

/// `meta` (a JSON object) with the arrays' directory added, then the arrays.
pub fn encode(mut meta: serde_json::Value, arrays: Vec<Array>) -> Vec<u8> {
    let mut offset = 0usize;
    let mut directory = Vec::new();
    for a in &arrays {
        directory.push(serde_json::json!({
            "name": a.name, "type": a.kind, "offset": offset, "length": a.length,
        }));
        offset += a.bytes.len().next_multiple_of(8);
    }
    meta["arrays"] = serde_json::Value::Array(directory);
    let mut header = meta.to_string().into_bytes();
    // The arrays start 8-aligned: magic and length are 8 bytes.
    header.resize(header.len().next_multiple_of(8), b' ');
    let mut out = Vec::with_capacity(8 + header.len() + offset);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&(header.len() as u32).to_le_bytes());
    out.extend_from_slice(&header);
    for a in arrays {
        let padded = a.bytes.len().next_multiple_of(8);
        out.extend_from_slice(&a.bytes);
        out.resize(out.len() + padded - a.bytes.len(), 0);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_sit_where_the_header_says() {
        let b = encode(
            serde_json::json!({"k": 1}),
            vec![Array::u8("a", vec![1, 2, 3]), Array::f32("b", &[1.5, -2.0])],
        );
        assert_eq!(&b[..4], MAGIC);
        let h = u32::from_le_bytes([b[4], b[5], b[6], b[7]]) as usize;
        assert_eq!(h % 8, 0);
        let meta: serde_json::Value =
            serde_json::from_slice(&b[8..8 + h]).expect("the header is JSON");
        assert_eq!(meta["k"], 1);
        let data = &b[8 + h..];
        let off = meta["arrays"][1]["offset"].as_u64().expect("offset") as usize;
        assert_eq!(off, 8);
        assert_eq!(&data[..3], &[1, 2, 3]);
        assert_eq!(
            f32::from_le_bytes(data[off..off + 4].try_into().expect("4")),
            1.5
        );
        assert_eq!(
            f32::from_le_bytes(data[off + 4..off + 8].try_into().expect("4")),
            -2.0
        );
    }
}
