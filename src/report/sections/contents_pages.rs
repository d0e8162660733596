//! Page numbers for the cover's contents list. Chromium's print does not implement CSS
//! `target-counter()`, so the booklet is printed once, the page of every section is read
//! back from the PDF's named destinations (each internal link `#id` of the contents list is
//! one: the catalog's `/Dests` maps it to a page object, whose place in the page tree is its
//! number), and printed again with the numbers. Hand-written: only the uncompressed
//! cross-reference table, catalog, page tree and `/Dests` dictionary of the PDF Chromium
//! writes are read (ISO 32000-1 §7.5.4, §7.7.2, §7.7.3, §12.3.2.3); anything else reads as
//! "no page numbers", never a wrong one.

use std::collections::BTreeMap;

/// Section id → page number (1-based).
pub(crate) type ContentsPages = BTreeMap<String, usize>;

/// Byte offsets of the objects, from the classic cross-reference table at `startxref`.
fn xref(pdf: &[u8]) -> Option<BTreeMap<usize, usize>> {
    let at = rfind(pdf, b"startxref")?;
    let off: usize = token(&pdf[at + 9..])?.parse().ok()?;
    let mut rest = pdf.get(off..)?.strip_prefix(b"xref")?;
    let mut out = BTreeMap::new();
    // subsections: "first count" then count entries of 20 bytes
    loop {
        rest = trim_start(rest);
        if rest.starts_with(b"trailer") {
            return Some(out);
        }
        let first: usize = token(rest)?.parse().ok()?;
        rest = trim_start(&rest[token(rest)?.len()..]);
        let count: usize = token(rest)?.parse().ok()?;
        rest = &rest[token(rest)?.len()..];
        rest = rest
            .strip_prefix(b"\r\n")
            .or_else(|| rest.strip_prefix(b"\n"))?;
        for i in 0..count {
            let e = rest.get(20 * i..20 * i + 20)?;
            if e.get(17) == Some(&b'n') {
                let o: usize = std::str::from_utf8(&e[..10]).ok()?.parse().ok()?;
                out.insert(first + i, o);
            }
        }
        rest = rest.get(20 * count..)?;
    }
}

fn trim_start(b: &[u8]) -> &[u8] {
    let n = b.iter().take_while(|c| c.is_ascii_whitespace()).count();
    &b[n..]
}

/// The first whitespace-delimited token of `b`.
fn token(b: &[u8]) -> Option<&str> {
    let b = trim_start(b);
    let n = b.iter().take_while(|c| !c.is_ascii_whitespace()).count();
    std::str::from_utf8(&b[..n]).ok().filter(|s| !s.is_empty())
}

fn find(h: &[u8], n: &[u8]) -> Option<usize> {
    h.windows(n.len()).position(|w| w == n)
}

fn rfind(h: &[u8], n: &[u8]) -> Option<usize> {
    h.windows(n.len()).rposition(|w| w == n)
}

/// The dictionary text of object `num` (up to `endobj` or `stream`).
fn object<'a>(pdf: &'a [u8], xref: &BTreeMap<usize, usize>, num: usize) -> Option<&'a str> {
    let body = pdf.get(*xref.get(&num)?..)?;
    let head = format!("{num} 0 obj");
    let body = body.strip_prefix(head.as_bytes())?;
    let end = [find(body, b"endobj"), find(body, b"stream")]
        .into_iter()
        .flatten()
        .min()?;
    std::str::from_utf8(&body[..end]).ok()
}

/// The object number of the reference after `key` in `dict` (`/Key N 0 R`).
fn reference(dict: &str, key: &str) -> Option<usize> {
    let at = dict.find(key)? + key.len();
    dict[at..].split_whitespace().next()?.parse().ok()
}

/// The object numbers of an array of references `[a 0 R b 0 R …]` after `key`.
fn references(dict: &str, key: &str) -> Option<Vec<usize>> {
    let at = dict.find(key)? + key.len();
    let open = dict[at..].find('[')? + at + 1;
    let close = dict[open..].find(']')? + open;
    let t: Vec<&str> = dict[open..close].split_whitespace().collect();
    t.chunks(3)
        .map(|c| match c {
            [n, "0", "R"] => n.parse().ok(),
            _ => None,
        })
        .collect()
}

/// Page objects in order, walking the page tree from `node` (depth-limited).
fn pages(
    pdf: &[u8],
    x: &BTreeMap<usize, usize>,
    node: usize,
    depth: usize,
    out: &mut Vec<usize>,
) -> Option<()> {
    let d = object(pdf, x, node)?;
    if d.contains("/Type /Pages") {
        if depth > 32 {
            return None;
        }
        for k in references(d, "/Kids")? {
            pages(pdf, x, k, depth + 1, out)?;
        }
    } else {
        out.push(node);
    }
    Some(())
}

/// The page of every named destination of `pdf`; empty when the file is not read as
/// expected.
pub fn dest_pages(pdf: &[u8]) -> ContentsPages {
    let read = || -> Option<ContentsPages> {
        let x = xref(pdf)?;
        let trailer = std::str::from_utf8(&pdf[rfind(pdf, b"trailer")?..]).ok()?;
        let catalog = object(pdf, &x, reference(trailer, "/Root")?)?;
        let mut order = vec![];
        pages(pdf, &x, reference(catalog, "/Pages")?, 0, &mut order)?;
        let dests = object(pdf, &x, reference(catalog, "/Dests")?)?;
        let mut out = ContentsPages::new();
        // "/name [P 0 R /XYZ …]"
        for part in dests.split('/').skip(1) {
            let Some((name, rest)) = part.split_once('[') else {
                continue;
            };
            let page: usize = match rest.split_whitespace().next().and_then(|p| p.parse().ok()) {
                Some(p) => p,
                None => continue,
            };
            if let Some(i) = order.iter().position(|p| *p == page) {
                out.insert(name.trim().to_string(), i + 1);
            }
        }
        Some(out)
    };
    read().unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::dest_pages;

    /// A PDF as Chromium writes it: objects, a classic cross-reference table, a trailer.
    fn pdf(objects: &[&str]) -> Vec<u8> {
        let mut out = b"%PDF-1.4\n".to_vec();
        let mut offsets = vec![];
        for (i, o) in objects.iter().enumerate() {
            offsets.push(out.len());
            out.extend(format!("{} 0 obj\n{o}\nendobj\n", i + 1).bytes());
        }
        let at = out.len();
        out.extend(format!("xref\n0 {}\n0000000000 65535 f \n", objects.len() + 1).bytes());
        for o in offsets {
            out.extend(format!("{o:010} 00000 n \n").bytes());
        }
        out.extend(
            format!(
                "trailer\n<</Size {} /Root 1 0 R>>\nstartxref\n{at}\n%%EOF\n",
                objects.len() + 1
            )
            .bytes(),
        );
        out
    }

    #[test]
    fn named_destinations_give_the_page_numbers_in_tree_order() {
        let p = pdf(&[
            "<</Type /Catalog /Pages 2 0 R /Dests 3 0 R>>",
            "<</Type /Pages /Count 3 /Kids [4 0 R 5 0 R]>>",
            "<</particulars [6 0 R /XYZ 0 822.4 0]\n/kg-limit [8 0 R /XYZ 0 133.1 0]\n/cover [7 0 R /XYZ 0 800 0]>>",
            "<</Type /Pages /Count 2 /Kids [7 0 R 6 0 R]>>",
            "<</Type /Pages /Count 1 /Kids [8 0 R]>>",
            "<</Type /Page /Parent 4 0 R>>",
            "<</Type /Page /Parent 4 0 R>>",
            "<</Type /Page /Parent 5 0 R>>",
        ]);
        let m = dest_pages(&p);
        assert_eq!(m["cover"], 1);
        assert_eq!(m["particulars"], 2);
        assert_eq!(m["kg-limit"], 3);
        assert_eq!(m.len(), 3);
    }

    #[test]
    fn anything_else_reads_as_no_page_numbers() {
        assert!(dest_pages(b"not a pdf").is_empty());
        let p = pdf(&[
            "<</Type /Catalog /Pages 2 0 R>>",
            "<</Type /Pages /Kids []>>",
        ]);
        assert!(dest_pages(&p).is_empty());
    }
}
