//! The page: the jobs as JSON in a `<script type="application/json">`
//! element (binary data in base64), `runner.js` after it, and the
//! `result` element it writes into; and the parsing of what the runner
//! wrote back.

use std::fmt::Write as _;

use crate::validate::consumer::{DepthTest, Job, Locations};
use crate::{CLEAR, TRANSFORMS_BINDING, Topology};

/// The runner script.
const RUNNER: &str = include_str!("runner.js");

/// The page that draws `jobs`.
pub(super) fn page(jobs: &[Job]) -> String {
    let mut json = String::new();
    json.push_str("{\"uniform_binding\":");
    let _ = write!(json, "{TRANSFORMS_BINDING}");
    json.push_str(",\"clear\":[");
    json.push_str(&numbers(&CLEAR));
    json.push_str("],\"locations\":{");
    // One page draws one scene's jobs (its frequencies), under one ABI.
    let locations = jobs
        .first()
        .map_or(Locations::of(&lightc::abi::Abi::default()), |j| j.locations);
    let _ = write!(
        json,
        "\"position\":{},\"normal\":{},\"texcoord\":{},\"tangent\":{}",
        locations.position, locations.normal, locations.texcoord, locations.tangent
    );
    json.push_str("},\"jobs\":[");
    for (k, job) in jobs.iter().enumerate() {
        if k > 0 {
            json.push(',');
        }
        job_json(&mut json, job);
    }
    json.push_str("]}");
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>lightc WebGL2</title></head><body>\n\
         <pre id=\"result\">the runner did not finish</pre>\n\
         <script id=\"jobs\" type=\"application/json\">{json}</script>\n\
         <script>\n{RUNNER}</script>\n</body></html>\n"
    )
}

fn job_json(json: &mut String, job: &Job) {
    let pair = |json: &mut String, name: &str, pair: &crate::validate::consumer::GlslPair| {
        let _ = write!(
            json,
            "\"{name}\":{{\"vertex\":{},\"fragment\":{}}}",
            string(&pair.vertex),
            string(&pair.fragment)
        );
    };
    json.push('{');
    pair(json, "points", &job.programs.points);
    json.push(',');
    pair(json, "triangles", &job.programs.triangles);
    json.push_str(",\"textures\":[");
    for (i, t) in job.textures.iter().enumerate() {
        if i > 0 {
            json.push(',');
        }
        let names: Vec<String> = lightc::abi::glsl_texture_names(t.group, t.binding)
            .iter()
            .map(|n| string(n))
            .collect();
        let levels: Vec<String> = t
            .levels
            .iter()
            .map(|l| {
                let layers: Vec<String> = l
                    .layers
                    .iter()
                    .map(|b| format!("\"{}\"", base64(b)))
                    .collect();
                format!(
                    "{{\"width\":{},\"height\":{},\"layers\":[{}]}}",
                    l.width,
                    l.height,
                    layers.join(",")
                )
            })
            .collect();
        let parameters: Vec<String> = t
            .sampling
            .parameters()
            .iter()
            .map(|(p, v)| format!("[{p},{v}]"))
            .collect();
        let _ = write!(
            json,
            "{{\"names\":[{}],\"cube\":{},\"internal_format\":{},\"component\":{},\
             \"levels\":[{}],\"parameters\":[{}],\"max_lod\":{}}}",
            names.join(","),
            t.cube,
            t.internal_format,
            t.component,
            levels.join(","),
            parameters.join(","),
            t.sampling.max_lod
        );
    }
    json.push_str("],\"passes\":[");
    for (i, pass) in job.passes.iter().enumerate() {
        if i > 0 {
            json.push(',');
        }
        let render = pass.render;
        let vertices: Vec<u8> = render
            .vertices()
            .iter()
            .flat_map(|v| v.position.iter().chain(&v.normal))
            .flat_map(|x| x.to_le_bytes())
            .collect();
        let surfaces: Vec<u8> = render
            .surfaces()
            .iter()
            .flat_map(|s| s.texcoord.iter().chain(&s.tangent))
            .flat_map(|x| x.to_le_bytes())
            .collect();
        let block = render.draws().first().map_or(0, |d| d.uniforms.len());
        let uniforms: Vec<u8> = render
            .draws()
            .iter()
            .flat_map(|d| d.uniforms.iter().copied())
            .collect();
        let ranges: Vec<String> = render
            .draws()
            .iter()
            .map(|d| format!("[{},{}]", d.range.start, d.range.end))
            .collect();
        let (function, clear) = match pass.depth {
            DepthTest::Less(d) => ("less", d),
            DepthTest::Greater(d) => ("greater", d),
        };
        let topology = match render.topology() {
            Topology::Points => "points",
            Topology::Triangles => "triangles",
        };
        let size = render.size();
        let _ = write!(
            json,
            "{{\"topology\":\"{topology}\",\"width\":{},\"height\":{},\"vertices\":\"{}\",\
             \"surfaces\":\"{}\",\"block\":{block},\"uniforms\":\"{}\",\"ranges\":[{}],\
             \"cull_back\":{},\"depth\":[\"{function}\",{}]}}",
            size.width,
            size.height,
            base64(&vertices),
            base64(&surfaces),
            base64(&uniforms),
            ranges.join(","),
            pass.cull_back,
            numbers(&[clear]),
        );
    }
    json.push_str("]}");
}

/// Numbers as JSON: every f32 prints exactly (Rust's shortest round trip).
fn numbers(values: &[f32]) -> String {
    values
        .iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// A JSON string literal, safe inside a `<script>` element (`<` is
/// escaped, so no `</script>` can end it early).
fn string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '<' => out.push_str("\\u003c"),
            c if u32::from(c) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Standard base64 with padding (what `atob` reads).
pub(super) fn base64(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for (i, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            if i <= chunk.len() {
                out.push(ALPHABET[((n >> shift) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// Decodes standard base64 (what `btoa` writes); `None` on a character
/// outside the alphabet or a length that is not a multiple of 4.
pub(super) fn unbase64(text: &str) -> Option<Vec<u8>> {
    let text = text.trim();
    if text.len() % 4 != 0 {
        return None;
    }
    let value = |c: u8| ALPHABET.iter().position(|&a| a == c).map(|v| v as u32);
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    for quad in text.as_bytes().chunks(4) {
        let pad = quad.iter().rev().take_while(|&&c| c == b'=').count();
        if pad > 2 {
            return None;
        }
        let mut n = 0u32;
        for &c in &quad[..4 - pad] {
            n = (n << 6) | value(c)?;
        }
        n <<= 6 * pad as u32;
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&bytes[..3 - pad]);
    }
    Some(out)
}

/// The text of the `result` element in a dumped page, with the HTML
/// serializer's escapes undone.
pub(super) fn result_text(dom: &str) -> Option<String> {
    let open = "<pre id=\"result\">";
    let start = dom.find(open)? + open.len();
    let end = start + dom[start..].find("</pre>")?;
    Some(
        dom[start..end]
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&quot;", "\"")
            .replace("&nbsp;", "\u{a0}")
            .replace("&amp;", "&"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips() {
        for n in 0..20u8 {
            let bytes: Vec<u8> = (0..n).map(|i| i.wrapping_mul(37).wrapping_add(n)).collect();
            assert_eq!(unbase64(&base64(&bytes)).as_deref(), Some(&bytes[..]));
        }
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
        assert_eq!(base64(b"M"), "TQ==");
        assert_eq!(unbase64("TQ"), None);
    }

    #[test]
    fn strings_cannot_close_the_script() {
        assert_eq!(string("a\"b</script>\n"), "\"a\\\"b\\u003c/script>\\n\"");
    }

    #[test]
    fn the_result_is_found_and_unescaped() {
        let dom = "<html><pre id=\"result\">job 0 error a &lt; b &amp;&amp; c</pre></html>";
        assert_eq!(result_text(dom).as_deref(), Some("job 0 error a < b && c"));
    }
}
