//! Grids of numbers that a screen reader reads as tables: egui lays a
//! [`egui::Grid`] out as a flat list of widgets, so a matrix's nine fields
//! would be read as nine numbers in a row. [`Table`] gives the grid the
//! AccessKit nodes of a table (a row node per row, a cell node around each
//! cell, row and column headers), without changing what is drawn: row
//! nodes and unseen headers are child `Ui`s that take no space, and each
//! cell is a scope the grid places as it placed the widget.

use egui::accesskit::Role;
use egui::{Id, Ui, UiBuilder};

/// The table's nodes while its grid is shown.
pub struct Table {
    table: Id,
    row: Id,
    rows: usize,
}

impl Table {
    /// A table named `name` in `ui` (the grid's own `Ui`); `salt` tells it
    /// from other tables in the same `Ui`.
    #[must_use]
    pub fn new(ui: &mut Ui, salt: &str, name: &str) -> Self {
        let table = node(
            ui,
            UiBuilder::new().id_salt(("table", salt)),
            Role::Table,
            Some(name),
        );
        Self {
            table,
            row: table,
            rows: 0,
        }
    }

    /// Starts the next row (the grid's `end_row` ends it).
    pub fn row(&mut self, ui: &mut Ui) {
        let builder = UiBuilder::new()
            .id_salt(("row", self.table, self.rows))
            .accessibility_parent(self.table);
        self.row = node(ui, builder, Role::Row, None);
        self.rows += 1;
    }

    /// A header that is read, not drawn: `role` is [`Role::ColumnHeader`]
    /// or [`Role::RowHeader`] (or [`Role::Cell`], the empty corner).
    pub fn unseen_header(&self, ui: &mut Ui, role: Role, name: &str) {
        let builder = UiBuilder::new()
            .id_salt(("header", self.row, name))
            .accessibility_parent(self.row);
        node(ui, builder, role, Some(name));
    }

    /// A cell of the current row holding what `add` adds, with `role`
    /// ([`Role::Cell`], or a header's role for a drawn header).
    pub fn cell<R>(&self, ui: &mut Ui, role: Role, add: impl FnOnce(&mut Ui) -> R) -> R {
        let builder = UiBuilder::new()
            .accessibility_parent(self.row)
            .accessibility_role(role);
        ui.scope_builder(builder, add).inner
    }

    /// Starts the row of column headers with its empty corner, the cell
    /// above the row headers.
    pub fn header_row(&mut self, ui: &mut Ui) {
        self.row(ui);
        self.unseen_header(ui, Role::Cell, "");
    }

    /// The column headers "column 1" … "column `columns`", read before the
    /// first row (the grids show none).
    pub fn numbered_columns(&mut self, ui: &mut Ui, columns: usize) {
        let t = crate::words::tr();
        self.header_row(ui);
        for c in 1..=columns {
            let name = crate::words::fill(t.table_column, &[&c.to_string()]);
            self.unseen_header(ui, Role::ColumnHeader, &name);
        }
    }

    /// Starts row `r` (from 1) with its unseen header "row `r`".
    pub fn numbered_row(&mut self, ui: &mut Ui, r: usize) {
        let t = crate::words::tr();
        self.row(ui);
        let name = crate::words::fill(t.table_row, &[&r.to_string()]);
        self.unseen_header(ui, Role::RowHeader, &name);
    }
}

/// A child `Ui` that takes no space, for its node alone.
fn node(ui: &mut Ui, builder: UiBuilder, role: Role, name: Option<&str>) -> Id {
    let mut builder = builder.accessibility_role(role);
    if let Some(name) = name.filter(|name| !name.is_empty()) {
        builder = builder.accessibility_label(name);
    }
    ui.new_child(builder).unique_id()
}
