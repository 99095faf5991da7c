//! The `eval` samples file: one `px,py,pz,nx,ny,nz` line per sample, or
//! `px,py,pz,nx,ny,nz,u,v` for a textured scene.

use crate::{Sample, Surface};

/// A malformed samples file, with the line and column of the problem.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}:{column}: {message}")]
pub struct SamplesError {
    /// The file name as given.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong and what is allowed.
    pub message: String,
}

/// Parses a samples file. Blank lines are skipped; every other line must be
/// six comma-separated finite numbers (whitespace around them is allowed).
pub fn parse(text: &str, file: &str) -> Result<Vec<Sample>, SamplesError> {
    Ok(parse_lines(text, file, false)?
        .into_iter()
        .map(|(sample, _)| sample)
        .collect())
}

/// Parses a samples file for a textured scene: each line is six numbers,
/// eight with the texture coordinate, `px,py,pz,nx,ny,nz,u,v` (six give
/// `u = v = 0`), or twelve with the tangent too,
/// `px,py,pz,nx,ny,nz,u,v,tx,ty,tz,tw` (fewer give [`Surface::default`]'s).
pub fn parse_textured(text: &str, file: &str) -> Result<Vec<(Sample, Surface)>, SamplesError> {
    parse_lines(text, file, true)
}

fn parse_lines(
    text: &str,
    file: &str,
    textured: bool,
) -> Result<Vec<(Sample, Surface)>, SamplesError> {
    let (most, shape) = if textured {
        (
            12,
            "`px,py,pz,nx,ny,nz`, `px,py,pz,nx,ny,nz,u,v` or `px,py,pz,nx,ny,nz,u,v,tx,ty,tz,tw`",
        )
    } else {
        (6, "`px,py,pz,nx,ny,nz`")
    };
    let exactly = if textured { "6, 8 or 12" } else { "exactly 6" };
    let mut samples = Vec::new();
    for (index, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let fail = |column: usize, message: String| SamplesError {
            file: file.to_string(),
            line: index + 1,
            column,
            message,
        };
        let mut values = [0.0f64; 12];
        let mut count = 0;
        let mut column = 1;
        for field in line.split(',') {
            let start = column + (field.len() - field.trim_start().len());
            column += field.chars().count() + 1;
            let token = field.trim();
            if count == most {
                return Err(fail(
                    start,
                    format!("too many numbers: each sample is {exactly}, {shape}"),
                ));
            }
            let value: f64 = token.parse().map_err(|_| {
                fail(
                    start,
                    format!("`{token}` is not a number; each sample is {shape}"),
                )
            })?;
            if !value.is_finite() {
                return Err(fail(
                    start,
                    format!("`{token}` is not finite; samples must be finite numbers"),
                ));
            }
            values[count] = value;
            count += 1;
        }
        if count != 6 && !(textured && (count == 8 || count == 12)) {
            return Err(fail(
                line.chars().count() + 1,
                format!("found {count} numbers; each sample is {exactly}, {shape}"),
            ));
        }
        let sample = Sample {
            position: [values[0], values[1], values[2]],
            normal: [values[3], values[4], values[5]],
        };
        let surface = Surface {
            texcoord: [values[6], values[7]],
            tangent: if count == 12 {
                [values[8], values[9], values[10], values[11]]
            } else {
                Surface::default().tangent
            },
        };
        samples.push((sample, surface));
    }
    Ok(samples)
}

/// Formats a colour as `r,g,b,a`, each in the shortest form that reads
/// back to the same `f32` (`f32: true`) or `f64`.
pub fn format_color(rgba: [f64; 4], f32: bool) -> String {
    let parts: Vec<String> = if f32 {
        rgba.iter().map(|&c| format!("{}", c as f32)).collect()
    } else {
        rgba.iter().map(|&c| format!("{c}")).collect()
    };
    parts.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_reports_positions() {
        let s = parse("0,0,0,0,0,1\n\n 1, 2 ,3,4,5,6\n", "s.txt").unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].normal, [4.0, 5.0, 6.0]);
        let e = parse("0,0,0,0,0\n", "s.txt").unwrap_err();
        assert_eq!((e.line, e.column), (1, 10));
        let e = parse("0,0,x,0,0,1\n", "s.txt").unwrap_err();
        assert_eq!((e.line, e.column), (1, 5));
        let e = parse("0,0,0,0,0,1\n0,0,0,0,0,1,7", "s.txt").unwrap_err();
        assert_eq!((e.line, e.column), (2, 13));
        assert!(parse("0,0,inf,0,0,1", "s.txt").is_err());
    }

    #[test]
    fn formats_round_trip() {
        assert_eq!(
            format_color([0.8400000000000001, 0.84, 0.84, 1.0], true),
            "0.84,0.84,0.84,1"
        );
        let x = 0.1f64 + 0.2;
        assert_eq!(
            format_color([x; 4], false)
                .split(',')
                .next()
                .unwrap()
                .parse::<f64>()
                .unwrap(),
            x
        );
    }
}
