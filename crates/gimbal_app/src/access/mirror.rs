//! AccessKit's tree, as the page's DOM mirror needs it: each frame's full
//! [`TreeUpdate`] from egui is reduced to the nodes a reader meets (an
//! unnamed container's children join its parent), compared with the last
//! frame's, and only what changed is written for `web/mirror.js`, as JSON.
//!
//! The JSON is `{"ppp":P,"root":ID,"nodes":[…],"gone":[ID…],"focus":ID}`;
//! each node `{"id","k","r","n","v","desc","num","min","max","step","t",
//! "d","e","lvl","b":[x,y,w,h],"c":[ID…],"a"}`, members left out where
//! unset. `k` is the element to make (see [`Kind`]), `r` its ARIA role, `n`
//! its name, `v` its value or text, `desc` its description, `num` … `step`
//! its number and range, `t` checked or pressed (`true`, `false`, `mixed`),
//! `d` disabled, `e` expanded, `lvl` a heading's level, `b` its bounds in
//! egui points (the page scales them by `ppp` and the canvas), `c` its
//! mirrored children in reading order, `a` the actions it takes (`c` click,
//! `f` focus, `s` set value, `i` increment, `d` decrement). Ids are decimal
//! strings: AccessKit's are `u64`, more than a JavaScript number holds
//! exactly.

use egui::accesskit::{Action, Node, NodeId, Role, Toggled, TreeUpdate};
use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;

/// The element a node becomes in the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `<button>`.
    Button,
    /// `<input type=checkbox>`.
    Check,
    /// `<input type=radio>`.
    Radio,
    /// `<input type=range>`.
    Range,
    /// `<input type=text role=spinbutton>`: typed, or stepped with the arrows.
    Spin,
    /// `<input type=text>`.
    Text,
    /// A `<div role=img>` that takes focus: the 3D view, its text alternative
    /// announced when it changes.
    View,
    /// A `<span>` of text.
    Static,
    /// A `<div>` that holds others.
    Group,
}

impl Kind {
    fn code(self) -> &'static str {
        match self {
            Self::Button => "button",
            Self::Check => "check",
            Self::Radio => "radio",
            Self::Range => "range",
            Self::Spin => "spin",
            Self::Text => "text",
            Self::View => "view",
            Self::Static => "static",
            Self::Group => "group",
        }
    }
}

/// The element and ARIA role for `role`, or `None` for a container that is
/// left out unless it is named (egui gives every `Ui` a node).
#[must_use]
pub fn kind_of(role: Role) -> Option<(Kind, &'static str)> {
    Some(match role {
        Role::Button | Role::DefaultButton | Role::Link | Role::DisclosureTriangle => {
            (Kind::Button, "")
        }
        Role::ComboBox => (Kind::Button, "combobox"),
        Role::MenuItem => (Kind::Button, "menuitem"),
        Role::Tab => (Kind::Button, "tab"),
        Role::Switch => (Kind::Check, "switch"),
        Role::CheckBox => (Kind::Check, ""),
        Role::RadioButton => (Kind::Radio, ""),
        Role::Slider => (Kind::Range, ""),
        // egui's scroll bar has no name, value or action: as a range it would
        // be a control that says and does nothing. It is left out; a focused
        // control asks to be scrolled into view instead (`web/mirror.js`),
        // and the text the bar scrolls is in the mirror whole.
        Role::ScrollBar => return None,
        Role::SpinButton | Role::NumberInput => (Kind::Spin, "spinbutton"),
        Role::TextInput | Role::MultilineTextInput | Role::SearchInput => (Kind::Text, ""),
        Role::Image => (Kind::View, "img"),
        Role::Label | Role::TextRun | Role::Paragraph => (Kind::Static, ""),
        Role::Heading => (Kind::Static, "heading"),
        Role::Alert => (Kind::Static, "alert"),
        Role::Status => (Kind::Static, "status"),
        Role::Cell | Role::LayoutTableCell => (Kind::Group, "cell"),
        Role::ColumnHeader => (Kind::Group, "columnheader"),
        Role::RowHeader => (Kind::Group, "rowheader"),
        Role::Row | Role::LayoutTableRow => (Kind::Group, "row"),
        Role::Table | Role::LayoutTable => (Kind::Group, "table"),
        Role::RowGroup => (Kind::Group, "rowgroup"),
        Role::Window | Role::Dialog => (Kind::Group, "dialog"),
        Role::Menu => (Kind::Group, "menu"),
        Role::TabList => (Kind::Group, "tablist"),
        Role::List => (Kind::Group, "list"),
        Role::ListItem => (Kind::Group, "listitem"),
        Role::Toolbar => (Kind::Group, "toolbar"),
        Role::RadioGroup => (Kind::Group, "radiogroup"),
        Role::ProgressIndicator => (Kind::Static, "progressbar"),
        _ => return None,
    })
}

/// A node as the page shows it: what is compared from frame to frame.
#[derive(Clone, Debug, PartialEq)]
struct Shown {
    kind: Kind,
    role: &'static str,
    name: String,
    value: String,
    description: String,
    numbers: [Option<f64>; 4],
    toggled: Option<Toggled>,
    disabled: bool,
    expanded: Option<bool>,
    level: Option<usize>,
    /// Bounds in points, rounded to a quarter point: sub-pixel motion is not
    /// worth a DOM write.
    bounds: Option<[i32; 4]>,
    children: Vec<NodeId>,
    actions: &'static str,
}

/// Quarter points per point in [`Shown::bounds`].
const BOUNDS_STEPS: f64 = 4.0;

/// The mirror's memory of what the page shows, and the writer of its changes.
#[derive(Debug, Default)]
pub struct Mirror {
    shown: HashMap<NodeId, Shown>,
    root: Option<NodeId>,
    focus: Option<NodeId>,
    pixels_per_point: f32,
}

impl Mirror {
    /// The changes `update` (a full tree, as egui sends each frame) makes to
    /// what the page shows, as the JSON the module doc describes, or `None`
    /// when the page is already right. The first call writes every node.
    #[must_use]
    pub fn changes(&mut self, update: &TreeUpdate, pixels_per_point: f32) -> Option<String> {
        let by_id: HashMap<NodeId, &Node> = update.nodes.iter().map(|(id, n)| (*id, n)).collect();
        let root = match &update.tree {
            Some(tree) => tree.root,
            None => self.root?,
        };
        let mut shown = HashMap::with_capacity(self.shown.len());
        let mut root_children = Vec::new();
        if let Some(node) = by_id.get(&root) {
            let mut walk = Walk {
                by_id: &by_id,
                labels: update
                    .nodes
                    .iter()
                    .flat_map(|(_, node)| node.labelled_by().iter().copied())
                    .collect(),
                seen: HashSet::from([root]),
                shown: &mut shown,
            };
            walk.collect(node, &mut root_children, 0);
        }
        let mut root_shown = by_id
            .get(&root)
            .map(|node| project(node, Kind::Group, ""))
            .unwrap_or_else(|| project(&Node::default(), Kind::Group, ""));
        root_shown.children = root_children;
        shown.insert(root, root_shown);
        let focus = Some(update.focus).filter(|id| shown.contains_key(id));

        let mut nodes: Vec<(&NodeId, &Shown)> = shown
            .iter()
            .filter(|(id, now)| self.shown.get(id) != Some(now))
            .collect();
        nodes.sort_by_key(|(id, _)| id.0);
        let mut gone: Vec<NodeId> = self
            .shown
            .keys()
            .filter(|id| !shown.contains_key(id))
            .copied()
            .collect();
        gone.sort_by_key(|id| id.0);
        let same = nodes.is_empty()
            && gone.is_empty()
            && focus == self.focus
            && Some(root) == self.root
            && pixels_per_point == self.pixels_per_point;
        let json = (!same).then(|| {
            let mut out = format!("{{\"ppp\":{pixels_per_point},\"root\":\"{}\"", root.0);
            out.push_str(",\"nodes\":[");
            for (i, (id, node)) in nodes.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                write_node(&mut out, **id, node);
            }
            out.push_str("],\"gone\":[");
            write_ids(&mut out, &gone);
            out.push(']');
            if let Some(focus) = focus {
                let _ = write!(out, ",\"focus\":\"{}\"", focus.0);
            }
            out.push('}');
            out
        });
        self.shown = shown;
        self.root = Some(root);
        self.focus = focus;
        self.pixels_per_point = pixels_per_point;
        json
    }

    /// Forgets what the page shows: the next [`Self::changes`] writes it all
    /// (the page's mirror was made anew).
    pub fn forget(&mut self) {
        *self = Self::default();
    }
}

/// How deep the tree is followed: egui's trees are a few dozen deep, and a
/// cycle in a malformed tree must not recurse forever.
const MAX_DEPTH: usize = 256;

/// One frame's walk over the tree.
struct Walk<'a> {
    by_id: &'a HashMap<NodeId, &'a Node>,
    /// The texts that name other nodes (a slider's label): read as those
    /// nodes' names, not again as text of their own.
    labels: HashSet<NodeId>,
    /// Every node met: a node listed twice, or a cycle, is walked once.
    seen: HashSet<NodeId>,
    shown: &'a mut HashMap<NodeId, Shown>,
}

impl Walk<'_> {
    /// The name `node`'s `labelled_by` gives it: the texts of the nodes it
    /// names, joined (egui names a slider's number field by the slider's label
    /// this way).
    fn name_from_labels(&self, node: &Node) -> String {
        let texts: Vec<&str> = node
            .labelled_by()
            .iter()
            .filter_map(|id| self.by_id.get(id))
            .filter_map(|label| label.label().or_else(|| label.value()))
            .collect();
        texts.join(" ")
    }

    /// Adds `node`'s children to `into` (the ids of a mirrored parent's
    /// children): each shown one with its own subtree in `shown`, each left-out
    /// container's children in its place.
    fn collect(&mut self, node: &Node, into: &mut Vec<NodeId>, depth: usize) {
        if depth > MAX_DEPTH {
            return;
        }
        for child_id in node.children() {
            let Some(child) = self.by_id.get(child_id).copied() else {
                continue;
            };
            if child.is_hidden() || !self.seen.insert(*child_id) {
                continue;
            }
            let kind = kind_of(child.role()).or_else(|| {
                // A named container (a labelled group of controls) is kept.
                child.label().is_some().then_some((Kind::Group, "group"))
            });
            match kind {
                // A label read as another node's name, or a spacer of blanks.
                Some((Kind::Static, _))
                    if self.labels.contains(child_id)
                        || child
                            .label()
                            .or_else(|| child.value())
                            .is_none_or(|text| text.trim().is_empty()) => {}
                Some((kind, role)) => {
                    let mut grandchildren = Vec::new();
                    if kind == Kind::Group || kind == Kind::View {
                        self.collect(child, &mut grandchildren, depth + 1);
                    }
                    let mut projected = project(child, kind, role);
                    if projected.name.is_empty() {
                        projected.name = self.name_from_labels(child);
                    }
                    projected.children = grandchildren;
                    self.shown.insert(*child_id, projected);
                    into.push(*child_id);
                }
                None => self.collect(child, into, depth + 1),
            }
        }
    }
}

fn project(node: &Node, kind: Kind, role: &'static str) -> Shown {
    let supports = |action| node.supports_action(action);
    let actions = match (
        supports(Action::Click),
        supports(Action::SetValue),
        supports(Action::Increment) || supports(Action::Decrement),
    ) {
        (true, true, _) => "cfs",
        (true, false, _) => "cf",
        (false, true, true) => "fsid",
        (false, true, false) => "fs",
        (false, false, _) if supports(Action::Focus) => "f",
        _ => "",
    };
    let round = |v: f64| (v * BOUNDS_STEPS).round() as i32;
    Shown {
        kind,
        role,
        name: node.label().unwrap_or_default().to_owned(),
        value: node.value().unwrap_or_default().to_owned(),
        description: node.description().unwrap_or_default().to_owned(),
        numbers: [
            node.numeric_value(),
            node.min_numeric_value(),
            node.max_numeric_value(),
            node.numeric_value_step(),
        ],
        toggled: node.toggled(),
        disabled: node.is_disabled(),
        expanded: node.is_expanded(),
        level: node.level(),
        bounds: node.bounds().map(|r| {
            [
                round(r.x0),
                round(r.y0),
                round(r.x1 - r.x0),
                round(r.y1 - r.y0),
            ]
        }),
        children: Vec::new(),
        actions,
    }
}

fn write_node(out: &mut String, id: NodeId, node: &Shown) {
    let _ = write!(out, "{{\"id\":\"{}\",\"k\":\"{}\"", id.0, node.kind.code());
    if !node.role.is_empty() {
        let _ = write!(out, ",\"r\":\"{}\"", node.role);
    }
    for (key, text) in [
        ("n", &node.name),
        ("v", &node.value),
        ("desc", &node.description),
    ] {
        if !text.is_empty() {
            let _ = write!(out, ",\"{key}\":");
            write_str(out, text);
        }
    }
    for (key, number) in ["num", "min", "max", "step"].iter().zip(node.numbers) {
        if let Some(n) = number.filter(|n| n.is_finite()) {
            let _ = write!(out, ",\"{key}\":{n}");
        }
    }
    if let Some(toggled) = node.toggled {
        let t = match toggled {
            Toggled::True => "true",
            Toggled::False => "false",
            Toggled::Mixed => "mixed",
        };
        let _ = write!(out, ",\"t\":\"{t}\"");
    }
    if node.disabled {
        out.push_str(",\"d\":1");
    }
    if let Some(expanded) = node.expanded {
        let _ = write!(out, ",\"e\":{expanded}");
    }
    if let Some(level) = node.level {
        let _ = write!(out, ",\"lvl\":{level}");
    }
    if let Some([x, y, w, h]) = node.bounds {
        let s = BOUNDS_STEPS;
        let [x, y, w, h] = [x, y, w, h].map(|v| f64::from(v) / s);
        let _ = write!(out, ",\"b\":[{x},{y},{w},{h}]");
    }
    out.push_str(",\"c\":[");
    write_ids(out, &node.children);
    out.push(']');
    if !node.actions.is_empty() {
        let _ = write!(out, ",\"a\":\"{}\"", node.actions);
    }
    out.push('}');
}

fn write_ids(out: &mut String, ids: &[NodeId]) {
    for (i, id) in ids.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        let _ = write!(out, "\"{}\"", id.0);
    }
}

/// `text` as a JSON string.
fn write_str(out: &mut String, text: &str) {
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if u32::from(c) < 0x20 || c == '\u{2028}' || c == '\u{2029}' => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::accesskit::{Rect, TreeId, TreeInfo};

    fn node(role: Role, label: &str, children: &[u64]) -> Node {
        let mut node = Node::new(role);
        if !label.is_empty() {
            node.set_label(label);
        }
        node.set_children(children.iter().map(|&c| NodeId(c)).collect::<Vec<_>>());
        node
    }

    fn tree(nodes: Vec<(u64, Node)>, focus: u64) -> TreeUpdate {
        TreeUpdate {
            nodes: nodes.into_iter().map(|(id, n)| (NodeId(id), n)).collect(),
            tree: Some(TreeInfo::new(NodeId(1))),
            tree_id: TreeId::ROOT,
            focus: NodeId(focus),
        }
    }

    fn lab(slider_value: f64) -> TreeUpdate {
        let mut slider = node(Role::Slider, "θ₂", &[]);
        slider.set_numeric_value(slider_value);
        slider.set_min_numeric_value(-180.0);
        slider.set_max_numeric_value(180.0);
        slider.add_action(Action::SetValue);
        slider.add_action(Action::Increment);
        slider.set_bounds(Rect::new(10.0, 20.0, 110.13, 40.0));
        let mut button = node(Role::Button, "Gimbal \"lock\"", &[]);
        button.add_action(Action::Click);
        button.add_action(Action::Focus);
        tree(
            vec![
                (1, node(Role::Window, "", &[2])),
                // An unnamed container: its children join the root's.
                (2, node(Role::GenericContainer, "", &[3, 4, 5])),
                (3, slider),
                (4, button),
                (5, node(Role::Label, "θ₂ is the middle angle", &[])),
            ],
            4,
        )
    }

    #[test]
    fn a_scroll_bar_is_left_out_and_what_it_scrolls_is_kept() {
        let mut mirror = Mirror::default();
        let update = tree(
            vec![
                (1, node(Role::Window, "", &[2, 3])),
                (
                    2,
                    node(
                        Role::Label,
                        "Gimbal lock: the outer and inner rings lie in one plane",
                        &[],
                    ),
                ),
                (3, node(Role::ScrollBar, "", &[])),
            ],
            1,
        );
        let changes = parse(&mirror.changes(&update, 1.0).expect("a first frame"));
        let ids: Vec<&str> = changes["nodes"]
            .as_array()
            .expect("nodes")
            .iter()
            .filter_map(|n| n["id"].as_str())
            .collect();
        assert_eq!(ids, ["1", "2"]);
    }

    fn parse(json: &str) -> serde_json::Value {
        serde_json::from_str(json).expect("the mirror writes JSON")
    }

    #[test]
    fn the_first_frame_writes_every_node_unnamed_containers_flattened() {
        let mut mirror = Mirror::default();
        let changes = parse(&mirror.changes(&lab(30.0), 2.0).expect("a first frame"));
        assert_eq!(changes["ppp"], 2.0);
        assert_eq!(changes["root"], "1");
        assert_eq!(changes["focus"], "4");
        let nodes = changes["nodes"].as_array().expect("nodes");
        let ids: Vec<&str> = nodes.iter().filter_map(|n| n["id"].as_str()).collect();
        assert_eq!(ids, ["1", "3", "4", "5"], "the container 2 is left out");
        assert_eq!(nodes[0]["c"], serde_json::json!(["3", "4", "5"]));
        assert_eq!(nodes[1]["k"], "range");
        assert_eq!(nodes[1]["n"], "θ₂");
        assert_eq!(nodes[1]["num"], 30.0);
        assert_eq!(nodes[1]["min"], -180.0);
        assert_eq!(nodes[1]["a"], "fsid");
        assert_eq!(nodes[1]["b"], serde_json::json!([10, 20, 100.25, 20]));
        assert_eq!(nodes[2]["n"], "Gimbal \"lock\"", "quotes survive");
        assert_eq!(nodes[2]["a"], "cf");
    }

    #[test]
    fn an_unchanged_frame_writes_nothing_and_a_change_only_its_node() {
        let mut mirror = Mirror::default();
        let _ = mirror.changes(&lab(30.0), 2.0);
        assert_eq!(mirror.changes(&lab(30.0), 2.0), None);
        let changes = parse(&mirror.changes(&lab(90.0), 2.0).expect("a change"));
        let nodes = changes["nodes"].as_array().expect("nodes");
        assert_eq!(nodes.len(), 1);
        assert_eq!(nodes[0]["id"], "3");
        assert_eq!(nodes[0]["num"], 90.0);
        assert_eq!(changes["gone"], serde_json::json!([]));
    }

    #[test]
    fn removed_nodes_are_gone_and_their_parent_rewritten() {
        let mut mirror = Mirror::default();
        let _ = mirror.changes(&lab(30.0), 2.0);
        let mut smaller = lab(30.0);
        smaller.nodes[1].1.set_children(vec![NodeId(3)]);
        smaller.nodes.truncate(3);
        smaller.focus = NodeId(1);
        let changes = parse(&mirror.changes(&smaller, 2.0).expect("a change"));
        assert_eq!(changes["gone"], serde_json::json!(["4", "5"]));
        assert_eq!(changes["nodes"][0]["id"], "1");
        assert_eq!(changes["nodes"][0]["c"], serde_json::json!(["3"]));
        assert_eq!(changes["focus"], "1");
        mirror.forget();
        let again = parse(&mirror.changes(&smaller, 2.0).expect("all again"));
        assert_eq!(again["nodes"].as_array().map(Vec::len), Some(2));
    }

    #[test]
    fn hidden_subtrees_and_cycles_are_left_out() {
        let mut hidden = node(Role::Button, "hidden", &[]);
        hidden.set_hidden();
        let update = tree(
            vec![
                (1, node(Role::Window, "", &[2, 3])),
                (2, hidden),
                // A malformed tree whose container holds itself.
                (3, node(Role::GenericContainer, "", &[3, 1])),
            ],
            1,
        );
        let changes = parse(&Mirror::default().changes(&update, 1.0).expect("a frame"));
        assert_eq!(changes["nodes"].as_array().map(Vec::len), Some(1));
    }

    #[test]
    fn a_field_is_named_by_the_text_it_is_labelled_by_which_is_not_read_again() {
        let mut text = node(Role::Label, "", &[]);
        text.set_value("θ₂");
        let mut field = node(Role::SpinButton, "", &[]);
        field.set_labelled_by(vec![NodeId(2)]);
        let mut other = node(Role::Label, "", &[]);
        other.set_value("a note");
        let mut spacer = node(Role::Label, "", &[]);
        spacer.set_value("   ");
        let update = tree(
            vec![
                (1, node(Role::Window, "", &[2, 3, 4, 5])),
                (2, text),
                (3, field),
                (4, other),
                (5, spacer),
            ],
            1,
        );
        let changes = parse(&Mirror::default().changes(&update, 1.0).expect("a frame"));
        let nodes = changes["nodes"].as_array().expect("nodes");
        let ids: Vec<&str> = nodes.iter().filter_map(|n| n["id"].as_str()).collect();
        assert_eq!(
            ids,
            ["1", "3", "4"],
            "the label is the field's name; blanks are left out"
        );
        assert_eq!(nodes[1]["n"], "θ₂");
        assert_eq!(nodes[2]["v"], "a note", "a label's text is its value");
    }

    #[test]
    fn a_table_keeps_its_rows_headers_and_cells() {
        let mut entry = node(Role::SpinButton, "r11", &[]);
        entry.set_numeric_value(1.0);
        let update = tree(
            vec![
                (1, node(Role::Window, "", &[2])),
                (2, node(Role::GenericContainer, "", &[3])),
                (3, node(Role::Table, "R", &[4, 7])),
                (4, node(Role::Row, "", &[5, 6])),
                (5, node(Role::Cell, "", &[])),
                (6, node(Role::ColumnHeader, "column 1", &[])),
                (7, node(Role::Row, "", &[8, 9])),
                (8, node(Role::RowHeader, "row 1", &[])),
                (9, node(Role::Cell, "", &[10])),
                (10, entry),
            ],
            1,
        );
        let changes = parse(&Mirror::default().changes(&update, 1.0).expect("a frame"));
        let nodes = changes["nodes"].as_array().expect("nodes");
        let role = |id: &str| {
            let node = nodes.iter().find(|n| n["id"] == id).expect("mirrored");
            (node["r"].as_str().unwrap_or(""), node["c"].clone())
        };
        assert_eq!(role("3"), ("table", serde_json::json!(["4", "7"])));
        assert_eq!(role("4").0, "row");
        assert_eq!(role("5").0, "cell", "the unnamed corner keeps its place");
        assert_eq!(role("6").0, "columnheader");
        assert_eq!(role("8").0, "rowheader");
        assert_eq!(role("9"), ("cell", serde_json::json!(["10"])));
    }

    #[test]
    fn control_characters_are_escaped() {
        let mut out = String::new();
        write_str(&mut out, "a\u{1}b\n\\\u{2028}");
        assert_eq!(
            serde_json::from_str::<String>(&out).ok().as_deref(),
            Some("a\u{1}b\n\\\u{2028}")
        );
    }
}
