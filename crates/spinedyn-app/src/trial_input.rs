//! What `analyze` does to a recording before the pipeline: the panel map (a panels file, which
//! overrides everything, or a marker-set preset), the frame range (`--frames A:B|visible`), the
//! static (`--static-frames A:B` of the trial or of `--static FILE`) and the alignment of the lab
//! axes (`--align auto`, `--lab-up`).

use nalgebra::{Matrix3, Vector3};
use perturbed_sitting::markers::{Body, MarkerData};
use perturbed_sitting::pipeline::{Named, PanelMap, iliac_spines};
use perturbed_sitting::static_pose::{auto_world_from_lab, world_from_lab_facing};

use crate::error::{AppError, Result};

/// Which frames of a recording to analyze (0-based; `Range(a, b)` is frames a..b, b excluded).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Frames {
    /// Every frame.
    #[default]
    All,
    /// Frames a..b (b excluded).
    Range(usize, usize),
    /// The longest span in which every panel has at least three markers, gaps up to the fill
    /// limit allowed.
    Visible,
}

impl std::str::FromStr for Frames {
    type Err = String;
    /// `all`, `visible` or `A:B` (0-based, B excluded).
    fn from_str(s: &str) -> std::result::Result<Frames, String> {
        match s {
            "all" => Ok(Frames::All),
            "visible" => Ok(Frames::Visible),
            _ => parse_range(s).map(|(a, b)| Frames::Range(a, b)),
        }
    }
}

/// `A:B` with A < B (0-based frame numbers, B excluded).
pub fn parse_range(s: &str) -> std::result::Result<(usize, usize), String> {
    let bad = || {
        format!(
            "frame range `{}` must be A:B (0-based frames, A < B, B excluded), `visible` or `all`",
            spinedyn_io::clip(s)
        )
    };
    let (a, b) = s.split_once(':').ok_or_else(bad)?;
    let a: usize = a.trim().parse().map_err(|_| bad())?;
    let b: usize = b.trim().parse().map_err(|_| bad())?;
    if a >= b {
        return Err(bad());
    }
    Ok((a, b))
}

/// A low-pass cutoff (`--cutoff`, Python `cutoff=`): a positive frequency in Hz, `none` (no
/// filtering) or `auto` (residual analysis per channel, Winter Sec. 3.4.4.3), as the pipeline's
/// `(cutoff_hz, auto_cutoff)`.
pub fn parse_cutoff(s: &str) -> std::result::Result<(Option<f64>, bool), String> {
    if s.eq_ignore_ascii_case("none") {
        return Ok((None, false));
    }
    if s.eq_ignore_ascii_case("auto") {
        return Ok((None, true));
    }
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok((Some(v), false)),
        _ => Err(format!(
            "cutoff `{}` must be a positive frequency in Hz, `none` or `auto`",
            spinedyn_io::clip(s)
        )),
    }
}

/// The lab axis that points up (`--lab-up x|y|z|-x|-y|-z`), as a unit lab vector.
pub fn parse_lab_up(s: &str) -> std::result::Result<Vector3<f64>, String> {
    let (sign, axis) = match s.strip_prefix('-') {
        Some(a) => (-1.0, a),
        None => (1.0, s.strip_prefix('+').unwrap_or(s)),
    };
    let v = match axis {
        "x" => Vector3::x(),
        "y" => Vector3::y(),
        "z" => Vector3::z(),
        _ => {
            return Err(format!(
                "--lab-up `{}` must be one of x, y, z, -x, -y, -z",
                spinedyn_io::clip(s)
            ));
        }
    };
    Ok(v * sign)
}

/// Frames a..b of `data`; out of range is an error naming the file and its frame count.
pub fn slice(
    data: &MarkerData,
    (a, b): (usize, usize),
    file: &str,
    what: &str,
) -> Result<MarkerData> {
    let n = data.time_s.len();
    if a >= b || b > n {
        return Err(AppError::Mismatch(format!(
            "{file}: {what} {a}:{b} out of range: the recording has frames 0..{n} (0-based, the end excluded)"
        )));
    }
    Ok(MarkerData {
        names: data.names.clone(),
        time_s: data.time_s[a..b].to_vec(),
        positions: data.positions[a..b].to_vec(),
    })
}

/// The longest span of frames in which every panel of `map` has at least three visible
/// markers, runs of at most `max_gap` frames without them allowed inside; `(first, end)` with end excluded.
pub fn visible_span(
    data: &MarkerData,
    map: &PanelMap,
    max_gap: usize,
    file: &str,
) -> Result<(usize, usize)> {
    let cols: Vec<Vec<usize>> = Body::ALL
        .iter()
        .map(|&b| map.names(b).iter().filter_map(|n| data.index(n)).collect())
        .filter(|c: &Vec<usize>| !c.is_empty())
        .collect();
    let ok: Vec<bool> = data
        .positions
        .iter()
        .map(|row| {
            cols.iter()
                .all(|c| c.iter().filter(|&&m| row[m].is_some()).count() >= 3)
        })
        .collect();
    let (mut best, mut start, mut gap) = (None::<(usize, usize)>, None::<usize>, 0usize);
    for (f, &good) in ok.iter().enumerate() {
        if good {
            let s = *start.get_or_insert(f);
            gap = 0;
            if best.is_none_or(|(a, b)| f + 1 - s > b - a) {
                best = Some((s, f + 1));
            }
        } else if start.is_some() {
            gap += 1;
            if gap > max_gap {
                start = None;
                gap = 0;
            }
        }
    }
    best.filter(|(a, b)| b - a >= 3).ok_or_else(|| {
        AppError::Mismatch(format!(
            "{file}: no span of frames in which every panel has 3 visible markers"
        ))
    })
}

/// The panel map: the panels file when given (it overrides the preset), else the preset applied
/// to the recording's labels (subject prefixes matched), else an error.
pub fn panel_map(
    panels: Option<&std::path::Path>,
    preset: Option<&str>,
    labels: &[String],
) -> Result<PanelMap> {
    match (panels, preset) {
        (Some(p), _) => Ok(perturbed_sitting::markers_io::read_panel_map(p)?),
        (None, Some(name)) => {
            let preset = perturbed_sitting::presets::preset(name).map_err(|e| AppError::Mismatch(e.to_string()))?;
            preset
                .panel_map(labels)
                .map_err(|e| AppError::Mismatch(e.to_string()))
        }
        (None, None) => Err(AppError::Mismatch(
            "give the panels: --preset NAME (plug-in-gait, qualisys-ias-ips, isb-trunk) or --panels FILE".into(),
        )),
    }
}

/// The lab axis (+-x, +-y, +-z) nearest to the direction from the pelvis panel's centroid to
/// the thorax panel's in the static: in an upright static the trunk points up. The default of
/// `--lab-up`: the C3D files' own POINT:X_SCREEN / Y_SCREEN cannot serve (the shared Qualisys
/// file, a z-up lab, states Y_SCREEN `-Z`).
pub fn static_up(stat: Named, map: &PanelMap) -> Result<Vector3<f64>> {
    let centroid = |names: &[String]| -> Result<Vector3<f64>> {
        let idx: Vec<usize> = names.iter().filter_map(|n| stat.data.index(n)).collect();
        let refs = perturbed_sitting::static_pose::reference(stat.data, &idx, stat.name)?;
        Ok(perturbed_sitting::static_pose::centroid(&refs))
    };
    let trunk = centroid(&map.th)? - centroid(&map.pv)?;
    let k = trunk.iamax();
    let mut up = Vector3::zeros();
    up[k] = trunk[k].signum();
    Ok(up)
}

/// Where the world axes of a measured trial come from (`--align`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Align {
    /// The panels file's `world_from_lab` (identity when it gives none).
    #[default]
    Panels,
    /// From the static ([`auto_alignment`]): the anterior direction from the iliac spines, or
    /// from the thorax markers when the pelvis names none.
    Auto,
    /// As [`Align::Auto`], the anterior direction always from the thorax markers.
    Thorax,
}

/// Where `--align auto` took the anterior direction from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AlignRoute {
    /// Mid-ASIS minus mid-PSIS (the pelvis panel's `asis`, `psis`).
    IliacSpines,
    /// The front thorax markers' centroid minus the back ones' (`th_front`, `th_back`).
    Thorax,
}

/// `--align auto`: world x is the lab's `up` (default [`static_up`]), world y the horizontal
/// part of the direction from the back of the body to its front in the static, world
/// z = x cross y (left). The front is the mid-ASIS point and the back the mid-PSIS point when
/// the map names the iliac spines (and `thorax` is false), else the centroids of the thorax
/// markers `th_front` (sternum, clavicle, xiphoid) and `th_back` (C7, T8, T10). `panels` names
/// the panels file or preset in the error when neither route has its markers. Returns the
/// rotation, the up axis and the route used.
pub fn auto_alignment(
    stat: Named,
    map: &PanelMap,
    up: Option<Vector3<f64>>,
    thorax: bool,
    panels: &str,
) -> Result<(Matrix3<f64>, Vector3<f64>, AlignRoute)> {
    let up = match up {
        Some(u) => u,
        None => static_up(stat, map)?,
    };
    let spines_named = map.asis.is_some() && map.psis.is_some();
    let (w, route) = if spines_named && !thorax {
        let spines = iliac_spines(stat, map, "--align auto")?;
        (auto_world_from_lab(&spines, &up), AlignRoute::IliacSpines)
    } else {
        let forward = thorax_forward(stat, map, panels)?;
        (world_from_lab_facing(&forward, &up), AlignRoute::Thorax)
    };
    let what = match route {
        AlignRoute::IliacSpines => "the pelvis (mid-PSIS to mid-ASIS)",
        AlignRoute::Thorax => "the thorax (back markers to front markers)",
    };
    let w = w.ok_or_else(|| {
        AppError::Mismatch(format!(
            "{}: --align auto: {what} points along the lab's up axis {:?}: is --lab-up right?",
            stat.name,
            up.as_slice()
        ))
    })?;
    Ok((w, up, route))
}

/// The front thorax markers' centroid minus the back ones' in the static (lab frame).
fn thorax_forward(stat: Named, map: &PanelMap, panels: &str) -> Result<Vector3<f64>> {
    let (Some(front), Some(back)) = (&map.th_front, &map.th_back) else {
        return Err(AppError::Mismatch(format!(
            "{panels}: --align auto needs the body's anterior direction, and the panels name neither the iliac spines \
             (`asis = [left, right]`, `psis = [left, right]` among PV = [{}]) nor the thorax's front and back markers \
             (`th_front`, e.g. sternum and clavicle, and `th_back`, e.g. C7 and T10, among TH = [{}])",
            spinedyn_io::clip(&map.pv.join(", ")),
            spinedyn_io::clip(&map.th.join(", "))
        )));
    };
    let centroid = |names: &[String]| -> Result<Vector3<f64>> {
        let idx = names
            .iter()
            .map(|n| {
                stat.data.index(n).ok_or_else(|| {
                    AppError::Mismatch(format!(
                        "{panels}: thorax marker `{}` of --align auto is not in {} (markers: {})",
                        spinedyn_io::clip(n),
                        stat.name,
                        spinedyn_io::clip(&stat.data.names.join(" "))
                    ))
                })
            })
            .collect::<Result<Vec<usize>>>()?;
        let refs = perturbed_sitting::static_pose::reference(stat.data, &idx, stat.name)?;
        Ok(perturbed_sitting::static_pose::centroid(&refs))
    };
    if front.is_empty() || back.is_empty() {
        return Err(AppError::Mismatch(format!(
            "{panels}: `th_front` and `th_back` must each name at least one thorax marker"
        )));
    }
    Ok(centroid(front)? - centroid(back)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lab_axes_parse_and_bad_ones_say_what_is_expected() {
        assert_eq!(parse_range("0:20"), Ok((0, 20)));
        assert!(parse_range("20:20").unwrap_err().contains("A < B"));
        assert!(parse_range("a:b").is_err());
        assert_eq!("visible".parse::<Frames>(), Ok(Frames::Visible));
        assert_eq!(parse_lab_up("-y"), Ok(-Vector3::y()));
        assert!(parse_lab_up("up").unwrap_err().contains("x, y, z"));
        assert_eq!(parse_cutoff("6"), Ok((Some(6.0), false)));
        assert_eq!(parse_cutoff("AUTO"), Ok((None, true)));
        assert_eq!(parse_cutoff("none"), Ok((None, false)));
        for bad in ["0", "-3", "nan", "inf", "fast"] {
            let e = parse_cutoff(bad).unwrap_err();
            assert!(e.contains("positive frequency"), "{bad}: {e}");
        }
    }

    /// Three markers per panel; a PV marker is hidden in frames 0-1, 5-6 and 10-12 of 16.
    #[test]
    fn the_visible_span_is_the_longest_with_gaps_up_to_the_fill_limit() {
        let names: Vec<String> = ["a", "b", "c", "d", "e", "f"].map(String::from).to_vec();
        let p = Some(Vector3::zeros());
        let positions: Vec<Vec<Option<Vector3<f64>>>> = (0..16)
            .map(|f| {
                let hidden = matches!(f, 0 | 1 | 5 | 6 | 10..=12);
                vec![if hidden { None } else { p }, p, p, p, p, p]
            })
            .collect();
        let data = MarkerData {
            names,
            time_s: (0..16).map(|f| f as f64).collect(),
            positions,
        };
        let map = PanelMap {
            pv: ["a", "b", "c"].map(String::from).to_vec(),
            th: ["d", "e", "f"].map(String::from).to_vec(),
            ..PanelMap::default()
        };
        // Gaps of 2 frames allowed: 2..10 (the 3-frame gap ends it); 3 allowed: 2..16.
        assert_eq!(visible_span(&data, &map, 2, "v").unwrap(), (2, 10));
        assert_eq!(visible_span(&data, &map, 3, "v").unwrap(), (2, 16));
        assert_eq!(visible_span(&data, &map, 1, "v").unwrap(), (2, 5));
        let e = slice(&data, (10, 20), "v.c3d", "--frames")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("v.c3d: --frames 10:20 out of range") && e.contains("0..16"),
            "{e}"
        );
    }

    /// A static of a subject facing `yaw` (rad, from lab x towards lab y) in a z-up lab: a
    /// pelvis panel of three posterior markers (no iliac spines) and a thorax panel with two
    /// markers on the front (sternum, xiphoid) and two on the back (C7, T10), the front ones
    /// also 3 cm apart sideways so that no marker pair alone gives the direction.
    fn yawed_static(yaw: f64) -> (MarkerData, PanelMap) {
        let ant = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
        let left = Vector3::new(-yaw.sin(), yaw.cos(), 0.0);
        let at = |a: f64, l: f64, up: f64| Some(ant * a + left * l + Vector3::new(0.3, -0.2, up));
        let row = vec![
            at(-0.08, 0.05, 1.0),
            at(-0.08, -0.05, 1.0),
            at(-0.10, 0.0, 1.05),
            at(0.10, 0.015, 1.40),
            at(0.12, -0.015, 1.25),
            at(-0.07, 0.0, 1.50),
            at(-0.09, 0.0, 1.30),
        ];
        let names: Vec<String> = ["p1", "p2", "p3", "STER", "XIPH", "C7", "T10"]
            .map(String::from)
            .to_vec();
        let data = MarkerData {
            names: names.clone(),
            time_s: vec![0.0, 0.01],
            positions: vec![row.clone(), row],
        };
        let map = PanelMap {
            pv: names[..3].to_vec(),
            th: names[3..].to_vec(),
            th_front: Some(names[3..5].to_vec()),
            th_back: Some(names[5..].to_vec()),
            ..PanelMap::default()
        };
        (data, map)
    }

    #[test]
    fn auto_alignment_without_iliac_spines_faces_the_thorax_markers() {
        for yaw_deg in [0.0, 20.0, -135.0, 170.0] {
            let yaw = f64::to_radians(yaw_deg);
            let (data, map) = yawed_static(yaw);
            let named = Named {
                data: &data,
                name: "s",
            };
            let (w, up, route) = auto_alignment(named, &map, None, false, "p.toml").unwrap();
            assert_eq!((up, route), (Vector3::z(), AlignRoute::Thorax));
            // Rows: world x = lab z, world y = the facing direction, world z = its left.
            let expected = Matrix3::new(
                0.0,
                0.0,
                1.0,
                yaw.cos(),
                yaw.sin(),
                0.0,
                -yaw.sin(),
                yaw.cos(),
                0.0,
            );
            // Means of two frames of the same numbers: rounding only.
            assert!((w - expected).amax() < 1e-12, "yaw {yaw_deg} deg: {w}");
        }
    }

    #[test]
    fn auto_alignment_without_either_route_names_the_panels_and_markers() {
        let (data, mut map) = yawed_static(0.3);
        map.th_back = None;
        let named = Named {
            data: &data,
            name: "s",
        };
        let e = auto_alignment(named, &map, None, false, "p.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("p.toml: --align auto")
                && e.contains("asis")
                && e.contains("th_back")
                && e.contains("PV = [p1, p2, p3]")
                && e.contains("TH = [STER, XIPH, C7, T10]"),
            "{e}"
        );
        map.th_back = Some(vec!["T8".into()]);
        let e = auto_alignment(named, &map, None, true, "p.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("`T8`") && e.contains("not in s"), "{e}");
    }

    #[test]
    fn the_default_up_axis_is_the_lab_axis_along_the_trunk() {
        let names: Vec<String> = ["a", "b", "c", "d", "e", "f"].map(String::from).to_vec();
        let v = |x, y, z| Some(Vector3::new(x, y, z));
        // A lab with -y up: the thorax markers 0.5 m below the pelvis markers in y.
        let row = vec![
            v(0.0, 0.0, 0.0),
            v(0.1, 0.0, 0.0),
            v(0.0, 0.0, 0.1),
            v(0.05, -0.5, 0.0),
            v(0.1, -0.5, 0.1),
            v(0.0, -0.55, 0.05),
        ];
        let data = MarkerData {
            names,
            time_s: vec![0.0],
            positions: vec![row],
        };
        let map = PanelMap {
            pv: ["a", "b", "c"].map(String::from).to_vec(),
            th: ["d", "e", "f"].map(String::from).to_vec(),
            ..PanelMap::default()
        };
        let named = Named {
            data: &data,
            name: "s",
        };
        assert_eq!(static_up(named, &map).unwrap(), -Vector3::y());
    }
}
