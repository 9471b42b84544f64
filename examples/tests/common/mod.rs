//! What the examples' tests share: the check that a plot's text lies off its data.

use std::path::Path;

/// Every text of the SVG at `path` (titles, legends, tick labels) lies off the data: no point of a series
/// falls inside a text's box.
pub fn assert_no_text_covers_data(path: &Path) {
    let svg = std::fs::read_to_string(path).unwrap();
    let boxes = svg_text_boxes(&svg);
    let series = svg_series(&svg);
    assert!(
        !boxes.is_empty() && !series.is_empty(),
        "{}",
        path.display()
    );
    for (text, [x0, y0, x1, y1]) in &boxes {
        let covered = series
            .iter()
            .flatten()
            .find(|&&(x, y)| x > *x0 && x < *x1 && y > *y0 && y < *y1);
        assert!(
            covered.is_none(),
            "{}: the text {text:?} at [{x0}, {y0}]–[{x1}, {y1}] covers the data point {covered:?}",
            path.display()
        );
    }
}

/// The value of attribute `name` in the tag `tag`.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    tag[at..].split('"').next()
}

/// The unrotated texts of an SVG with their boxes [x0, y0, x1, y1]: the glyphs are at most a font size
/// high and 0.6 of it wide (sans-serif averages about 0.5), below the `y` that `dy="0.76em"` anchors.
fn svg_text_boxes(svg: &str) -> Vec<(String, [f64; 4])> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let (tag, rest) = t.split_once('>')?;
            if tag.contains("transform") {
                return None; // the rotated y-axis descriptions, left of the charts
            }
            let text = rest.split("</text>").next()?.trim().to_string();
            let num = |name| attribute(tag, name)?.parse::<f64>().ok();
            let (x, y, size) = (num("x")?, num("y")?, num("font-size")?);
            let width = 0.6 * size * text.chars().count() as f64;
            let x0 = match attribute(tag, "text-anchor") {
                Some("middle") => x - width / 2.0,
                Some("end") => x - width,
                _ => x,
            };
            Some((text, [x0, y, x0 + width, y + size]))
        })
        .collect()
}

/// The data series of an SVG: the polylines of more than a few points (grid lines have two).
fn svg_series(svg: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let points = attribute(p.split('>').next()?, "points")?;
            let xy: Vec<(f64, f64)> = points
                .split_whitespace()
                .filter_map(|pt| {
                    let (x, y) = pt.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect();
            (xy.len() > 10).then_some(xy)
        })
        .collect()
}
