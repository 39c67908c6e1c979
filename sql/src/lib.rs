//! SQL over ray maps and the criterion language.
//!
//! Not built yet: this crate will register a ray map's tables in a DataFusion session and
//! compile criteria to logical plans (issue 4). It exists now so that the workspace has its
//! final shape and the dependency direction `sql -> format` is fixed from the start.
