//! PDF bytes that depend on the drawing alone. svg2pdf 0.13 keeps its fonts and each resource
//! dictionary in hash maps, so from run to run it writes the fonts' objects in another order,
//! numbers them otherwise and lists `/fo0` and `/fo1` the other way round: the same pages in
//! different bytes. [`canonical`] rewrites such a PDF in one order fixed by its content: every
//! dictionary's keys sorted, and the objects numbered in the order a walk from the trailer
//! (keys in that order, arrays in theirs) first meets them. Streams are kept byte for byte.

use std::collections::{BTreeMap, HashMap, HashSet};

use lopdf::{Dictionary, Document, Object, ObjectId};

/// Every object reachable from `obj`, in first-met order, appended to `order`.
fn walk(doc: &Document, obj: &Object, seen: &mut HashSet<ObjectId>, order: &mut Vec<ObjectId>) {
    match obj {
        Object::Reference(id) if seen.insert(*id) => {
            order.push(*id);
            if let Some(target) = doc.objects.get(id) {
                walk(doc, target, seen, order);
            }
        }
        Object::Array(items) => {
            for item in items {
                walk(doc, item, seen, order);
            }
        }
        Object::Dictionary(d) => walk_dict(doc, d, seen, order),
        Object::Stream(s) => walk_dict(doc, &s.dict, seen, order),
        _ => {}
    }
}

fn walk_dict(
    doc: &Document,
    d: &Dictionary,
    seen: &mut HashSet<ObjectId>,
    order: &mut Vec<ObjectId>,
) {
    let sorted: BTreeMap<&Vec<u8>, &Object> = d.iter().collect();
    for value in sorted.values() {
        walk(doc, value, seen, order);
    }
}

/// `obj` with its references renumbered by `map` and every dictionary's keys sorted.
fn rewrite(obj: &Object, map: &HashMap<ObjectId, ObjectId>) -> Object {
    match obj {
        Object::Reference(id) => Object::Reference(*map.get(id).unwrap_or(id)),
        Object::Array(items) => Object::Array(items.iter().map(|o| rewrite(o, map)).collect()),
        Object::Dictionary(d) => Object::Dictionary(rewrite_dict(d, map)),
        Object::Stream(s) => {
            let mut s = s.clone();
            s.dict = rewrite_dict(&s.dict, map);
            Object::Stream(s)
        }
        other => other.clone(),
    }
}

fn rewrite_dict(d: &Dictionary, map: &HashMap<ObjectId, ObjectId>) -> Dictionary {
    let sorted: BTreeMap<&Vec<u8>, &Object> = d.iter().collect();
    let mut out = Dictionary::new();
    for (key, value) in sorted {
        out.set(key.clone(), rewrite(value, map));
    }
    out
}

/// The PDF `bytes` rewritten in its canonical order (see the module's docs): two PDFs of the
/// same pages come out byte for byte the same, whatever order their objects were written in.
pub fn canonical(bytes: &[u8]) -> Result<Vec<u8>, String> {
    let doc = Document::load_mem(bytes).map_err(|e| e.to_string())?;
    let mut seen = HashSet::new();
    let mut order = Vec::new();
    walk_dict(&doc, &doc.trailer, &mut seen, &mut order);
    // Objects nothing refers to (none in svg2pdf's output) follow, in their old order.
    for id in doc.objects.keys() {
        if seen.insert(*id) {
            order.push(*id);
        }
    }
    let map: HashMap<ObjectId, ObjectId> = order
        .iter()
        .enumerate()
        .map(|(i, id)| (*id, (i as u32 + 1, 0)))
        .collect();
    let mut out = Document::with_version(doc.version.clone());
    for id in &order {
        if let Some(obj) = doc.objects.get(id) {
            out.objects.insert(map[id], rewrite(obj, &map));
        }
    }
    out.trailer = rewrite_dict(&doc.trailer, &map);
    out.max_id = order.len() as u32;
    let mut buf = Vec::with_capacity(bytes.len());
    out.save_to(&mut buf).map_err(|e| e.to_string())?;
    Ok(buf)
}
