//! Trajectories with the scene as glTF 2.0 (`.gltf` + `.bin`, or one `.glb`), for Blender or
//! any glTF viewer.
//!
//! - Each object (and each detector) is a node with a mesh of flat-shaded triangles and a
//!   semi-transparent material in its colour (`alphaMode: BLEND`, double-sided).
//! - The rays are one node `rays` with one primitive of mode `LINES` (two vertices per
//!   segment, so each segment has its own colour), attributes `POSITION` and `COLOR_0`
//!   (normalized RGBA bytes), interleaved 16 bytes per vertex, and an unlit material
//!   (`KHR_materials_unlit`, used but not required) so that the colours show as they are.
//!
//! The binary buffer is written to disk as the rays come (geometry first), so an export of
//! millions of rays needs no memory for them; the JSON, which needs the counts and bounds,
//! is written at the end.

use std::fs::File;
use std::io::{BufWriter, Read, Write};
use std::path::{Path, PathBuf};

use serde_json::{Value, json};

use crate::Error;
#[cfg(doc)]
use crate::paint::Painter;
use crate::rows::ChunkRows;
use crate::scene::{Owner, SceneGeometry};

const ARRAY_BUFFER: u32 = 34962;
const FLOAT: u32 = 5126;
const UNSIGNED_BYTE: u32 = 5121;
const LINES: u32 = 1;
const TRIANGLES: u32 = 4;
/// Bytes per ray vertex: position (3 x f32) and colour (4 x u8).
const RAY_STRIDE: u64 = 16;

fn io(path: &Path, e: std::io::Error) -> Error {
    Error::Output(format!("{}: {e}", path.display()))
}

/// sRGB byte to the linear value glTF colour factors use.
fn linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// A glTF export in progress.
#[derive(Debug)]
pub struct GltfWriter {
    path: PathBuf,
    binary: bool,
    bin_tmp: PathBuf,
    bin: BufWriter<File>,
    bin_len: u64,
    json: Value,
    ray_vertices: u64,
    min: [f32; 3],
    max: [f32; 3],
}

/// What an export wrote.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GltfSummary {
    pub meshes: usize,
    pub ray_segments: u64,
    pub bytes: u64,
}

impl GltfWriter {
    /// Start writing `path` (`.glb`: one binary file; otherwise `.gltf` with a `.bin` beside
    /// it) with the scene's geometry.
    pub fn create(path: &Path, scene: &SceneGeometry) -> Result<GltfWriter, Error> {
        let binary = path.extension().and_then(|e| e.to_str()) == Some("glb");
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("export");
        let bin_tmp = path.with_file_name(format!(".{name}.bin.tmp"));
        let file = File::create(&bin_tmp).map_err(|e| io(&bin_tmp, e))?;
        let mut w = GltfWriter {
            path: path.to_path_buf(),
            binary,
            bin_tmp,
            bin: BufWriter::new(file),
            bin_len: 0,
            json: json!({
                "asset": { "version": "2.0", "generator": concat!("raymap ", env!("CARGO_PKG_VERSION")) },
                "scene": 0,
                "scenes": [{ "nodes": [] }],
                "nodes": [], "meshes": [], "materials": [], "accessors": [], "bufferViews": [],
            }),
            ray_vertices: 0,
            min: [f32::INFINITY; 3],
            max: [f32::NEG_INFINITY; 3],
        };
        w.write_geometry(scene)?;
        Ok(w)
    }

    fn push(&mut self, key: &str, v: Value) -> usize {
        let list = self.json[key].as_array_mut();
        match list {
            Some(l) => {
                l.push(v);
                l.len() - 1
            }
            None => 0,
        }
    }

    fn write_bytes(&mut self, bytes: &[u8]) -> Result<(), Error> {
        self.bin
            .write_all(bytes)
            .map_err(|e| io(&self.bin_tmp, e))?;
        self.bin_len += bytes.len() as u64;
        Ok(())
    }

    fn write_geometry(&mut self, scene: &SceneGeometry) -> Result<(), Error> {
        let triangles = scene.triangles();
        let mut owners: Vec<Owner> = triangles.iter().map(|t| t.owner).collect();
        owners.sort();
        owners.dedup();
        for owner in owners {
            let tris: Vec<_> = triangles.iter().filter(|t| t.owner == owner).collect();
            let (name, colour, alpha) = match owner {
                Owner::Object(o) => (
                    scene
                        .objects
                        .get(usize::from(o))
                        .cloned()
                        .unwrap_or_else(|| format!("object {o}")),
                    tris[0].colour,
                    0.3,
                ),
                Owner::Detector(d) => (
                    scene
                        .detectors
                        .get(usize::from(d))
                        .map_or_else(|| format!("detector {d}"), |x| format!("detector {}", x.0)),
                    tris[0].colour,
                    0.5,
                ),
            };
            let mut positions = Vec::with_capacity(tris.len() * 36);
            let mut normals = Vec::with_capacity(tris.len() * 36);
            let mut lo = [f32::INFINITY; 3];
            let mut hi = [f32::NEG_INFINITY; 3];
            for t in &tris {
                let n = t.normal().as_vec3().to_array();
                for c in t.corners {
                    let p = c.as_vec3().to_array();
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                        positions.extend_from_slice(&p[k].to_le_bytes());
                        normals.extend_from_slice(&n[k].to_le_bytes());
                    }
                }
            }
            let count = tris.len() * 3;
            let pos_view = self.view(positions.len() as u64, None);
            self.write_bytes(&positions)?;
            let nor_view = self.view(normals.len() as u64, None);
            self.write_bytes(&normals)?;
            let pos = self.push(
                "accessors",
                json!({ "bufferView": pos_view, "componentType": FLOAT, "count": count,
                        "type": "VEC3", "min": lo, "max": hi }),
            );
            let nor = self.push(
                "accessors",
                json!({ "bufferView": nor_view, "componentType": FLOAT, "count": count, "type": "VEC3" }),
            );
            let material = self.push(
                "materials",
                json!({
                    "name": name,
                    "pbrMetallicRoughness": {
                        "baseColorFactor": [linear(colour[0]), linear(colour[1]), linear(colour[2]), alpha],
                        "metallicFactor": 0.0, "roughnessFactor": 0.6,
                    },
                    "alphaMode": "BLEND", "doubleSided": true,
                }),
            );
            let mesh = self.push(
                "meshes",
                json!({ "name": name, "primitives": [{
                    "attributes": { "POSITION": pos, "NORMAL": nor },
                    "mode": TRIANGLES, "material": material }] }),
            );
            let node = self.push("nodes", json!({ "name": name, "mesh": mesh }));
            if let Some(n) = self.json["scenes"][0]["nodes"].as_array_mut() {
                n.push(json!(node));
            }
        }
        Ok(())
    }

    fn view(&mut self, len: u64, stride: Option<u64>) -> usize {
        let mut v = json!({ "buffer": 0, "byteOffset": self.bin_len, "byteLength": len, "target": ARRAY_BUFFER });
        if let Some(s) = stride {
            v["byteStride"] = json!(s);
        }
        self.push("bufferViews", v)
    }

    /// Add a chunk's segments (two vertices each), coloured `colours` (one per row, as
    /// [`Painter::row_colours`] gives them).
    pub fn add_chunk(&mut self, rows: &ChunkRows, colours: &[[u8; 3]]) -> Result<(), Error> {
        let p = rows.positions()?;
        let segments = rows.segments();
        let mut bytes = Vec::with_capacity(segments * 2 * RAY_STRIDE as usize);
        for (i, c) in colours.iter().enumerate().take(rows.rows()) {
            if !rows.segment[i] {
                continue;
            }
            for v in [i, i + 1] {
                for (k, axis) in p.iter().enumerate() {
                    let x = axis[v];
                    self.min[k] = self.min[k].min(x);
                    self.max[k] = self.max[k].max(x);
                    bytes.extend_from_slice(&x.to_le_bytes());
                }
                bytes.extend_from_slice(&[c[0], c[1], c[2], 255]);
            }
        }
        self.ray_vertices += 2 * segments as u64;
        self.write_bytes(&bytes)
    }

    /// Write the JSON (and the container for `.glb`), then move the files into place.
    pub fn finish(mut self) -> Result<GltfSummary, Error> {
        let segments = self.ray_vertices / 2;
        if self.ray_vertices > 0 {
            let ray_bytes = self.ray_vertices * RAY_STRIDE;
            let offset = self.bin_len - ray_bytes;
            let view = self.push(
                "bufferViews",
                json!({ "buffer": 0, "byteOffset": offset, "byteLength": ray_bytes,
                        "byteStride": RAY_STRIDE, "target": ARRAY_BUFFER }),
            );
            let pos = self.push(
                "accessors",
                json!({ "bufferView": view, "byteOffset": 0, "componentType": FLOAT,
                        "count": self.ray_vertices, "type": "VEC3", "min": self.min, "max": self.max }),
            );
            let col = self.push(
                "accessors",
                json!({ "bufferView": view, "byteOffset": 12, "componentType": UNSIGNED_BYTE,
                        "normalized": true, "count": self.ray_vertices, "type": "VEC4" }),
            );
            let material = self.push(
                "materials",
                json!({ "name": "rays", "pbrMetallicRoughness": { "baseColorFactor": [1.0, 1.0, 1.0, 1.0] },
                        "extensions": { "KHR_materials_unlit": {} } }),
            );
            let mesh = self.push(
                "meshes",
                json!({ "name": "rays", "primitives": [{
                    "attributes": { "POSITION": pos, "COLOR_0": col },
                    "mode": LINES, "material": material }] }),
            );
            let node = self.push("nodes", json!({ "name": "rays", "mesh": mesh }));
            if let Some(n) = self.json["scenes"][0]["nodes"].as_array_mut() {
                n.push(json!(node));
            }
            self.json["extensionsUsed"] = json!(["KHR_materials_unlit"]);
        }
        self.bin.flush().map_err(|e| io(&self.bin_tmp, e))?;
        let meshes = self.json["meshes"].as_array().map_or(0, Vec::len);
        let bin_name = self.path.with_extension("bin");
        let mut buffer = json!({ "byteLength": self.bin_len });
        if !self.binary {
            let uri = bin_name
                .file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("export.bin");
            buffer["uri"] = json!(uri);
        }
        self.json["buffers"] = json!([buffer]);
        for key in ["meshes", "materials", "accessors", "bufferViews"] {
            if self.json[key].as_array().is_some_and(Vec::is_empty)
                && let Some(o) = self.json.as_object_mut()
            {
                o.remove(key);
            }
        }
        let text = serde_json::to_string(&self.json)
            .map_err(|e| Error::Output(format!("glTF JSON: {e}")))?;
        let name = self
            .path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("export");
        let tmp = self.path.with_file_name(format!(".{name}.tmp"));
        let mut out = BufWriter::new(File::create(&tmp).map_err(|e| io(&tmp, e))?);
        let bytes = if self.binary {
            let mut json_chunk = text.into_bytes();
            while json_chunk.len() % 4 != 0 {
                json_chunk.push(b' ');
            }
            let bin_padded = self.bin_len.div_ceil(4) * 4;
            let total = 12 + 8 + json_chunk.len() as u64 + 8 + bin_padded;
            let total32 = u32::try_from(total)
                .map_err(|_| Error::Output(format!("{}: a .glb holds at most 4 GiB ({total} bytes here); export fewer rays or write .gltf", self.path.display())))?;
            let mut head = Vec::with_capacity(28);
            head.extend_from_slice(b"glTF");
            head.extend_from_slice(&2u32.to_le_bytes());
            head.extend_from_slice(&total32.to_le_bytes());
            head.extend_from_slice(&(json_chunk.len() as u32).to_le_bytes());
            head.extend_from_slice(b"JSON");
            out.write_all(&head).map_err(|e| io(&tmp, e))?;
            out.write_all(&json_chunk).map_err(|e| io(&tmp, e))?;
            out.write_all(&(bin_padded as u32).to_le_bytes())
                .map_err(|e| io(&tmp, e))?;
            out.write_all(b"BIN\0").map_err(|e| io(&tmp, e))?;
            let mut bin = File::open(&self.bin_tmp).map_err(|e| io(&self.bin_tmp, e))?;
            let mut buf = vec![0u8; 1 << 20];
            loop {
                let n = bin.read(&mut buf).map_err(|e| io(&self.bin_tmp, e))?;
                if n == 0 {
                    break;
                }
                out.write_all(&buf[..n]).map_err(|e| io(&tmp, e))?;
            }
            out.write_all(&vec![0u8; (bin_padded - self.bin_len) as usize])
                .map_err(|e| io(&tmp, e))?;
            std::fs::remove_file(&self.bin_tmp).map_err(|e| io(&self.bin_tmp, e))?;
            total
        } else {
            out.write_all(text.as_bytes()).map_err(|e| io(&tmp, e))?;
            std::fs::rename(&self.bin_tmp, &bin_name).map_err(|e| io(&bin_name, e))?;
            text.len() as u64 + self.bin_len
        };
        out.flush().map_err(|e| io(&tmp, e))?;
        drop(out);
        std::fs::rename(&tmp, &self.path).map_err(|e| io(&self.path, e))?;
        Ok(GltfSummary {
            meshes,
            ray_segments: segments,
            bytes,
        })
    }
}
