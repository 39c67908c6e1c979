//! `select_rays('criterion')`: a table function that puts a criterion inside SQL.

use crate::compile::compile;
use crate::criteria::parse_any;
use crate::tables::MapTables;
use datafusion::catalog::{TableFunctionArgs, TableFunctionImpl, TableProvider};
use datafusion::common::{ScalarValue, plan_err};
use datafusion::datasource::{ViewTable, provider_as_source};
use datafusion::logical_expr::{Expr, JoinType, LogicalPlanBuilder, col};
use raymap_format::RayMap;
use std::sync::Arc;

/// `select_rays('criterion')`: the `rays` rows of the selected rays, for use in SQL.
#[derive(Debug)]
pub struct SelectRays {
    map: Arc<RayMap>,
    tables: MapTables,
}

impl SelectRays {
    pub fn new(map: Arc<RayMap>, tables: MapTables) -> SelectRays {
        SelectRays { map, tables }
    }
}

impl TableFunctionImpl for SelectRays {
    fn call_with_args(
        &self,
        args: TableFunctionArgs,
    ) -> datafusion::error::Result<Arc<dyn TableProvider>> {
        let text = match args.exprs() {
            [Expr::Literal(ScalarValue::Utf8(Some(s)), _)] => s.clone(),
            _ => return plan_err!("select_rays takes one text argument: a criterion"),
        };
        let bound = parse_any(&text)
            .and_then(|c| c.bind(&self.map.manifest().scene, &text))
            .map_err(|e| datafusion::error::DataFusionError::Plan(e.to_string()))?;
        let ids = compile(&bound, &self.tables, None)
            .map_err(|e| datafusion::error::DataFusionError::Plan(e.to_string()))?;
        let rays = LogicalPlanBuilder::scan(
            "rays",
            provider_as_source(Arc::clone(&self.tables.rays)),
            None,
        )?
        .build()?;
        let names: Vec<Expr> = self
            .tables
            .rays
            .schema()
            .fields()
            .iter()
            .map(|f| col(format!("rays.{}", f.name())))
            .collect();
        let plan = LogicalPlanBuilder::from(ids)
            .alias("selected")?
            .join(
                rays,
                JoinType::Inner,
                (vec!["selected.ray_id"], vec!["rays.ray_id"]),
                None,
            )?
            .project(names)?
            .build()?;
        Ok(Arc::new(ViewTable::new(
            plan,
            Some(format!("select_rays('{text}')")),
        )))
    }
}
