//! End-to-end tests of the libraries together: one binary, one module per topic.

mod e2e;
