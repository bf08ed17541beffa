//! The object tree under construction: CSG and list nesting, and the numbering of "scene
//! objects" that `65` transforms and textures refer to.
//!
//! The original numbers scene objects 1, 2, ... in file order: every object record (a polygon
//! file or a text block is one), every CSG open (`66 0`) and every list open (`67 0`). Records
//! may refer to any earlier one, even inside a closed group, so objects live in an arena until
//! the end of the list and the tree is built last.

use crate::cursor::Res;
use crate::error::Error;
use crate::model::{CsgOp, Location, Object, ObjectKind, Texture, Transform};
use crate::warning::WarningKind;

/// Deepest nesting of CSG nodes and lists.
pub(crate) const MAX_DEPTH: usize = 256;

/// One arena entry.
struct Node {
    object: Object,
    children: Vec<usize>,
    /// For CSG nodes: index into `children` where the second operand starts.
    right_start: Option<usize>,
}

/// An open CSG node or list.
struct Open {
    node: usize,
    is_csg: bool,
    location: Location,
}

/// The objects read so far.
#[derive(Default)]
pub(crate) struct Arena {
    nodes: Vec<Option<Node>>,
    top: Vec<usize>,
    open: Vec<Open>,
    /// Arena index of scene object `n` at `scene_objects[n - 1]`.
    scene_objects: Vec<usize>,
}

/// What `66 1` / `66 2` / `67 1` do.
pub(crate) enum Close {
    /// `66 1`: the first CSG operand ends.
    CsgNext,
    /// `66 2`: the CSG node ends.
    CsgEnd,
    /// `67 1`: the list ends.
    ListEnd,
}

impl Arena {
    /// True when no object was read.
    pub fn is_empty(&self) -> bool {
        self.scene_objects.is_empty()
    }

    /// Adds an object (a primitive, or a group being opened) as the next scene object.
    pub fn push(&mut self, object: Object) -> usize {
        let idx = self.nodes.len();
        self.nodes.push(Some(Node {
            object,
            children: Vec::new(),
            right_start: None,
        }));
        match self.open.last() {
            Some(g) => self.node_mut(g.node).children.push(idx),
            None => self.top.push(idx),
        }
        self.scene_objects.push(idx);
        idx
    }

    /// Adds a CSG node or list and opens it. Nesting is limited to [`MAX_DEPTH`] levels (the
    /// original's default CSG limit), which also bounds recursion over the tree.
    pub fn open(&mut self, object: Object) -> Res<()> {
        if self.open.len() >= MAX_DEPTH {
            return Err(Error::Syntax {
                location: object.location,
                message: format!("CSG nodes and lists are nested more than {MAX_DEPTH} deep"),
            });
        }
        let is_csg = matches!(object.kind, ObjectKind::Csg { .. });
        let location = object.location.clone();
        let node = self.push(object);
        self.open.push(Open {
            node,
            is_csg,
            location,
        });
        Ok(())
    }

    /// Handles `66 1`, `66 2` and `67 1`, with the original's checks; returns a warning for a
    /// list of fewer than two objects (the original refuses it; we accept it).
    pub fn close(&mut self, how: Close, at: &Location) -> Res<Option<WarningKind>> {
        let err = |message: String| Error::Syntax {
            location: at.clone(),
            message,
        };
        let (record, want_csg) = match how {
            Close::CsgNext => ("66 1 (second CSG operand)", true),
            Close::CsgEnd => ("66 2 (end of CSG)", true),
            Close::ListEnd => ("67 1 (end of list)", false),
        };
        let Some(g) = self.open.last() else {
            let what = if want_csg {
                "CSG node (66 0)"
            } else {
                "list (67 0)"
            };
            return Err(err(format!("{record} without an open {what}")));
        };
        if g.is_csg != want_csg {
            let (open_what, close_first) = if g.is_csg {
                ("a CSG node", "66 2")
            } else {
                ("a list", "67 1")
            };
            return Err(err(format!(
                "{record} while {open_what} opened at line {} is still open (close it with \
                 {close_first} first)",
                g.location.line
            )));
        }
        let node_idx = g.node;
        let opened_line = g.location.line;
        let node = self.node_mut(node_idx);
        let n = node.children.len();
        match how {
            Close::CsgNext => {
                if node.right_start.is_some() {
                    return Err(err(format!(
                        "{record}: the CSG node opened at line {opened_line} already has its \
                         second operand"
                    )));
                }
                if n == 0 {
                    return Err(err(format!(
                        "{record}: the first operand of the CSG node opened at line \
                         {opened_line} is empty"
                    )));
                }
                node.right_start = Some(n);
                Ok(None)
            }
            Close::CsgEnd => {
                match node.right_start {
                    None => {
                        return Err(err(format!(
                            "{record}: the CSG node opened at line {opened_line} has no second \
                             operand (66 1 is missing)"
                        )))
                    }
                    Some(r) if r == n => {
                        return Err(err(format!(
                            "{record}: the second operand of the CSG node opened at line \
                             {opened_line} is empty"
                        )))
                    }
                    Some(_) => {}
                }
                self.open.pop();
                Ok(None)
            }
            Close::ListEnd => {
                self.open.pop();
                Ok((n < 2).then_some(WarningKind::ShortList {
                    opened_line,
                    objects: n,
                }))
            }
        }
    }

    /// Fails if a group is still open at the end of the objects.
    pub fn check_closed(&self) -> Res<()> {
        match self.open.last() {
            None => Ok(()),
            Some(g) => Err(Error::Syntax {
                location: g.location.clone(),
                message: if g.is_csg {
                    "this CSG node is never closed (66 2 is missing before the end of the \
                     objects)"
                        .into()
                } else {
                    "this list is never closed (67 1 is missing before the end of the objects)"
                        .into()
                },
            }),
        }
    }

    /// Resolves a 1-based scene object id (`0` = the last one when `zero_is_last`).
    pub fn resolve(&self, id: i64, zero_is_last: bool, what: &str, at: &Location) -> Res<usize> {
        let n = self.scene_objects.len();
        let idx = if id == 0 && zero_is_last {
            n as i64
        } else {
            id
        };
        if n == 0 {
            return Err(Error::Syntax {
                location: at.clone(),
                message: format!("{what} before any object"),
            });
        }
        if idx < 1 || idx as usize > n {
            let lowest = if zero_is_last { 0 } else { 1 };
            return Err(Error::Syntax {
                location: at.clone(),
                message: format!(
                    "{what} names object {id}, but only {n} object{} {} it (expected \
                     {lowest}..{n}{})",
                    if n == 1 { "" } else { "s" },
                    if n == 1 { "precedes" } else { "precede" },
                    if zero_is_last {
                        ", 0 = the last one"
                    } else {
                        ""
                    }
                ),
            });
        }
        Ok(self.scene_objects[idx as usize - 1])
    }

    /// Composes a `65` transform onto an object: applied after the ones it already has.
    pub fn transform(&mut self, node: usize, t: Transform) {
        let o = &mut self.node_mut(node).object;
        o.transform = Some(match o.transform {
            None => t,
            Some(old) => t.after(&old),
        });
    }

    /// Attaches a texture to an object.
    pub fn texture(&mut self, node: usize, t: Texture) {
        self.node_mut(node).object.textures.push(t);
    }

    fn node_mut(&mut self, idx: usize) -> &mut Node {
        // Invariant: indices come from `push` and nodes are only taken out by `build`.
        self.nodes[idx]
            .as_mut()
            .expect("arena node present until build")
    }

    /// Builds the tree (consumes the arena's contents).
    pub fn build(&mut self) -> Vec<Object> {
        let top = std::mem::take(&mut self.top);
        top.into_iter().filter_map(|i| self.take(i)).collect()
    }

    fn take(&mut self, idx: usize) -> Option<Object> {
        let node = self.nodes.get_mut(idx)?.take()?;
        let mut object = node.object;
        let mut children: Vec<Object> = node
            .children
            .into_iter()
            .filter_map(|c| self.take(c))
            .collect();
        match &mut object.kind {
            ObjectKind::Csg { left, right, .. } => {
                let r = node
                    .right_start
                    .unwrap_or(children.len())
                    .min(children.len());
                *right = children.split_off(r);
                *left = children;
            }
            ObjectKind::List(list) => *list = children,
            _ => {}
        }
        Some(object)
    }
}

/// The placeholder kind of a CSG node before its children are known.
pub(crate) fn csg_placeholder(op: CsgOp) -> ObjectKind {
    ObjectKind::Csg {
        op,
        left: Vec::new(),
        right: Vec::new(),
    }
}
