//! SQL helpers where plain SQL is clumsy: event bits by name, quantized columns as floats,
//! detector regions.
//!
//! | helper | meaning |
//! |---|---|
//! | `has_event(events, 'specular')` | the event bit is set (any of `'a|b'`) |
//! | `event_names(events)` | `'refraction|detected'` |
//! | `dequant(x)` | a u16 quantity (colour channel, cos, u, v) as a float in [0, 1] |
//! | `dequant_normal(x)` | an i16 normal component as a float in [-1, 1] |
//! | `in_region(u, v, 'ellipse(0.5, 0.5, 0.2, 0.2)')` | the stored relative position is inside |

use crate::criteria::region_contains;
use arrow_array::cast::AsArray;
use arrow_array::types::{Int16Type, UInt16Type, UInt32Type};
use arrow_array::{ArrayRef, BooleanArray, Float64Array, StringArray};
use arrow_schema::DataType;
use datafusion::common::{ScalarValue, exec_err};
use datafusion::error::Result;
use datafusion::logical_expr::{ColumnarValue, ScalarUDF, Volatility, create_udf};
use datafusion::prelude::SessionContext;
use raymap_format::detector::Region;
use raymap_format::{event_bit, event_names};
use std::sync::Arc;

/// Register every helper in the session.
pub fn register(ctx: &SessionContext) {
    ctx.register_udf(create_udf(
        "has_event",
        vec![DataType::UInt32, DataType::Utf8],
        DataType::Boolean,
        Volatility::Immutable,
        Arc::new(has_event),
    ));
    ctx.register_udf(create_udf(
        "event_names",
        vec![DataType::UInt32],
        DataType::Utf8,
        Volatility::Immutable,
        Arc::new(names),
    ));
    ctx.register_udf(create_udf(
        "dequant",
        vec![DataType::UInt16],
        DataType::Float64,
        Volatility::Immutable,
        Arc::new(|args| map_float::<UInt16Type>(args, |x| f64::from(x) / 65535.0)),
    ));
    ctx.register_udf(create_udf(
        "dequant_normal",
        vec![DataType::Int16],
        DataType::Float64,
        Volatility::Immutable,
        Arc::new(|args| map_float::<Int16Type>(args, |x| f64::from(x) / 32767.0)),
    ));
    ctx.register_udf(in_region());
}

/// `in_region(u, v, 'rect(..)')`, also used by compiled criteria.
pub fn in_region() -> ScalarUDF {
    create_udf(
        "in_region",
        vec![DataType::UInt16, DataType::UInt16, DataType::Utf8],
        DataType::Boolean,
        Volatility::Immutable,
        Arc::new(in_region_impl),
    )
}

/// The text form of a region that [`Region::parse`] reads back to the same numbers
/// (Rust prints the shortest decimal that round-trips).
pub fn region_text(r: &Region) -> String {
    match *r {
        Region::Rect { u0, v0, u1, v1 } => format!("rect({u0:?}, {v0:?}, {u1:?}, {v1:?})"),
        Region::Ellipse { cu, cv, ru, rv } => format!("ellipse({cu:?}, {cv:?}, {ru:?}, {rv:?})"),
    }
}

/// The helpers' arguments as arrays of one length.
fn arrays(args: &[ColumnarValue]) -> Result<Vec<ArrayRef>> {
    let rows = args
        .iter()
        .find_map(|a| match a {
            ColumnarValue::Array(a) => Some(a.len()),
            ColumnarValue::Scalar(_) => None,
        })
        .unwrap_or(1);
    args.iter().map(|a| a.to_array(rows)).collect()
}

/// A constant text argument (event names, a region): parsed once per batch.
fn constant_text<'a>(arg: &'a ColumnarValue, function: &str) -> Result<&'a str> {
    match arg {
        ColumnarValue::Scalar(ScalarValue::Utf8(Some(s)))
        | ColumnarValue::Scalar(ScalarValue::LargeUtf8(Some(s)))
        | ColumnarValue::Scalar(ScalarValue::Utf8View(Some(s))) => Ok(s),
        _ => exec_err!("{function}: the last argument must be a constant text"),
    }
}

fn has_event(args: &[ColumnarValue]) -> Result<ColumnarValue> {
    let names = constant_text(&args[1], "has_event")?;
    let mut mask = 0;
    for name in names.split('|').map(str::trim) {
        match event_bit(name, u32::MAX, "event") {
            Ok(bit) => mask |= bit,
            Err(message) => return exec_err!("has_event: {message}"),
        }
    }
    let a = arrays(&args[..1])?;
    let events = a[0].as_primitive::<UInt32Type>();
    let out: BooleanArray = events.iter().map(|e| e.map(|e| e & mask != 0)).collect();
    Ok(ColumnarValue::Array(Arc::new(out)))
}

fn names(args: &[ColumnarValue]) -> Result<ColumnarValue> {
    let a = arrays(args)?;
    let events = a[0].as_primitive::<UInt32Type>();
    let out: StringArray = events
        .iter()
        .map(|e| e.map(|e| event_names(e).join("|")))
        .collect();
    Ok(ColumnarValue::Array(Arc::new(out)))
}

fn map_float<T: arrow_array::ArrowPrimitiveType>(
    args: &[ColumnarValue],
    f: impl Fn(T::Native) -> f64,
) -> Result<ColumnarValue> {
    let a = arrays(args)?;
    let out: Float64Array = a[0].as_primitive::<T>().iter().map(|x| x.map(&f)).collect();
    Ok(ColumnarValue::Array(Arc::new(out)))
}

fn in_region_impl(args: &[ColumnarValue]) -> Result<ColumnarValue> {
    let text = constant_text(&args[2], "in_region")?;
    let region = match Region::parse(text) {
        Ok(r) => r,
        Err(e) => return exec_err!("in_region: {e}"),
    };
    let a = arrays(&args[..2])?;
    let (u, v) = (
        a[0].as_primitive::<UInt16Type>(),
        a[1].as_primitive::<UInt16Type>(),
    );
    let out: BooleanArray = u
        .iter()
        .zip(v.iter())
        .map(|(u, v)| Some(region_contains(&region, u?, v?)))
        .collect();
    Ok(ColumnarValue::Array(Arc::new(out)))
}
