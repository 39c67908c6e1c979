//! Results handed to Python as Arrow through the PyCapsule interface: `__arrow_c_array__`
//! and `__arrow_c_stream__` (what pyarrow, polars and DuckDB take without a copy), and the
//! numeric arrays also through numpy's `__array_interface__`. The data stay in the Rust
//! buffers; Python holds them through the objects below (no copy, no `unsafe` here: the
//! Arrow C structs cross in pyo3's capsules, released by Arrow's own drop).

use std::ffi::CStr;
use std::sync::{Arc, Mutex};

use arrow_array::ffi::{FFI_ArrowArray, FFI_ArrowSchema, to_ffi};
use arrow_array::ffi_stream::FFI_ArrowArrayStream;
use arrow_array::{Array as _, ArrayRef, RecordBatchReader};
use arrow_schema::{DataType, SchemaRef};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyCapsule, PyDict, PyTuple};

const SCHEMA: &CStr = c"arrow_schema";
const ARRAY: &CStr = c"arrow_array";
const STREAM: &CStr = c"arrow_array_stream";

fn arrow_error(e: arrow_schema::ArrowError) -> PyErr {
    PyRuntimeError::new_err(e.to_string())
}

/// A one-dimensional numeric column (ray ids, a detector's cells): an Arrow array, and a
/// numpy array by `numpy.asarray` (with `shape`, a 2-D one) over the same memory.
#[pyclass(frozen, module = "raymap._raymap", name = "Array")]
#[derive(Debug)]
pub struct Array {
    array: ArrayRef,
    shape: Vec<usize>,
}

impl Array {
    pub fn new(array: ArrayRef, shape: Vec<usize>) -> Array {
        Array { array, shape }
    }

    /// numpy's type string of the array's values.
    fn typestr(&self) -> PyResult<&'static str> {
        match self.array.data_type() {
            DataType::UInt64 => Ok("<u8"),
            DataType::Float64 => Ok("<f8"),
            DataType::UInt32 => Ok("<u4"),
            other => Err(PyValueError::new_err(format!(
                "no numpy view of an Arrow {other} array"
            ))),
        }
    }
}

#[pymethods]
impl Array {
    fn __len__(&self) -> usize {
        self.array.len()
    }

    /// numpy's array interface (version 3): `numpy.asarray(a)` views the Rust buffer, read
    /// only, and keeps this object alive while it does.
    #[getter]
    fn __array_interface__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let data = self.array.to_data();
        let width = self.array.data_type().primitive_width().unwrap_or(1);
        let address = data
            .buffers()
            .first()
            .map_or(0, |b| b.as_ptr() as usize + data.offset() * width);
        let d = PyDict::new(py);
        d.set_item("shape", PyTuple::new(py, &self.shape)?)?;
        d.set_item("typestr", self.typestr()?)?;
        d.set_item("data", (address, true))?;
        d.set_item("version", 3)?;
        Ok(d)
    }

    #[pyo3(signature = (requested_schema = None))]
    fn __arrow_c_array__<'py>(
        &self,
        py: Python<'py>,
        requested_schema: Option<Bound<'py, PyAny>>,
    ) -> PyResult<(Bound<'py, PyCapsule>, Bound<'py, PyCapsule>)> {
        // The schema a consumer asks for is a hint (the interface's rule); ours is exact.
        let _ = requested_schema;
        let (array, schema): (FFI_ArrowArray, FFI_ArrowSchema) =
            to_ffi(&self.array.to_data()).map_err(arrow_error)?;
        Ok((
            PyCapsule::new_with_value(py, schema, SCHEMA)?,
            PyCapsule::new_with_value(py, array, ARRAY)?,
        ))
    }

    fn __arrow_c_schema__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyCapsule>> {
        let schema = FFI_ArrowSchema::try_from(self.array.data_type()).map_err(arrow_error)?;
        PyCapsule::new_with_value(py, schema, SCHEMA)
    }

    /// The shape numpy sees: `(n,)`, or `(rows, columns)` for a detector's grid.
    #[getter]
    fn shape<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, &self.shape)
    }
}

/// Record batches, read once: `__arrow_c_stream__` hands the whole stream to a consumer
/// (`pyarrow.table(s)`, `polars.DataFrame(s)`, `duckdb.arrow(s)`).
#[pyclass(frozen, module = "raymap._raymap", name = "Stream")]
pub struct Stream {
    schema: SchemaRef,
    reader: Mutex<Option<Box<dyn RecordBatchReader + Send>>>,
}

impl std::fmt::Debug for Stream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Stream")
            .field("schema", &self.schema)
            .finish_non_exhaustive()
    }
}

impl Stream {
    pub fn new(reader: Box<dyn RecordBatchReader + Send>) -> Stream {
        Stream {
            schema: reader.schema(),
            reader: Mutex::new(Some(reader)),
        }
    }

    /// The reader, taken: a stream is read once.
    fn take(&self) -> PyResult<Box<dyn RecordBatchReader + Send>> {
        self.reader
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take()
            .ok_or_else(|| {
                PyRuntimeError::new_err(
                    "this result was already read: a stream is read once (run the query again)",
                )
            })
    }

    pub fn of_batches(schema: SchemaRef, batches: Vec<arrow_array::RecordBatch>) -> Stream {
        Stream::new(Box::new(arrow_array::RecordBatchIterator::new(
            batches.into_iter().map(Ok),
            schema,
        )))
    }
}

#[pymethods]
impl Stream {
    #[pyo3(signature = (requested_schema = None))]
    fn __arrow_c_stream__<'py>(
        &self,
        py: Python<'py>,
        requested_schema: Option<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyCapsule>> {
        let _ = requested_schema;
        let reader = self.take()?;
        PyCapsule::new_with_value(py, FFI_ArrowArrayStream::new(reader), STREAM)
    }

    fn __arrow_c_schema__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyCapsule>> {
        let schema = FFI_ArrowSchema::try_from(self.schema.as_ref()).map_err(arrow_error)?;
        PyCapsule::new_with_value(py, schema, SCHEMA)
    }

    /// Read the whole stream here (the GIL released, Ctrl-C answered) into a stream of the
    /// same batches, moved, not copied: what `Table.to_pyarrow()` reads, so that an error while
    /// the query runs is raised as raymap's exception (pyarrow would turn it into its own).
    fn _collect(&self, py: Python<'_>) -> PyResult<Stream> {
        let reader = self.take()?;
        let schema = Arc::clone(&self.schema);
        let read = crate::work::interruptible(py, move || {
            reader.collect::<Result<Vec<_>, arrow_schema::ArrowError>>()
        })?;
        match read {
            Ok(batches) => Ok(Stream::of_batches(schema, batches)),
            Err(arrow_schema::ArrowError::ExternalError(e)) => {
                match e.downcast::<raymap_sql::Error>() {
                    Ok(e) => Err(crate::error::sql(*e)),
                    Err(e) => Err(crate::error::message(e.to_string())),
                }
            }
            Err(e) => Err(crate::error::message(e.to_string())),
        }
    }

    /// The column names.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.schema
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect()
    }
}

/// An Arrow array of the ids (no copy of the vector).
pub fn ids(ids: Vec<u64>) -> Array {
    let n = ids.len();
    let a = arrow_array::UInt64Array::new(ids.into(), None);
    Array::new(Arc::new(a), vec![n])
}

/// A float grid, `rows` x `columns`, row by row.
pub fn grid(values: Vec<f64>, rows: usize, columns: usize) -> Array {
    let a = arrow_array::Float64Array::new(values.into(), None);
    Array::new(Arc::new(a), vec![rows, columns])
}
