//! Maps of an earlier format minor stay queryable: the 1.0 fixture (no `rays.faces`) reads
//! through SQL with nulls in the added column, and criteria that would use it fall back to
//! `segments` there.

use std::path::Path;

use arrow_array::cast::AsArray;
use arrow_array::types::Int64Type;
use raymap_sql::{QueryOptions, Selector, map_tables};

#[test]
fn a_1_0_map_has_null_faces_and_is_not_decided_by_them() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../format/tests/data/1.0/small.raymap");
    let map = raymap_format::RayMap::open(&root).expect("open the 1.0 fixture");
    let tables = map_tables(&map, QueryOptions::default()).expect("tables");
    assert!(!tables.ray_faces, "a 1.0 map has no faces mask");
    let s = Selector::new(map, QueryOptions::default()).expect("selector");
    let plan = s
        .sql_plan("SELECT count(*) AS n, count(faces) AS f FROM rays")
        .expect("plan");
    let batches = s.collect(plan).expect("run");
    let b = &batches[0];
    let n = b.column(0).as_primitive::<Int64Type>().value(0);
    let f = b.column(1).as_primitive::<Int64Type>().value(0);
    assert_eq!((n, f), (20, 0), "20 rays, all with a null faces mask");
}
