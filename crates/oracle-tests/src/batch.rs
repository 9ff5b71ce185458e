//! A batch of oracle evaluations: one model, several oracle backends, many states, one
//! Python process; results expanded to 39-axis vectors and matrices in axis order.

use dh_model::{
    BaseMotion, ExternalForce, Jacobian, JointMatrix, JointVector, Model, NUM_AXES, NUM_SEGMENTS,
    SEGMENT_NAMES, State,
};
use nalgebra::{DMatrix, DVector, Vector3};

use crate::error::{OracleError, Result};
use crate::python::{TempDir, run_in};
use crate::request::{
    BackendResult, BackendSpec, BaseSpec, Chain, IDENTITY, PointSpec, Quantity, Request,
    StateResult, StateSpec,
};

/// One oracle backend of a batch.
#[derive(Clone, Debug)]
pub enum Oracle {
    /// Pinocchio on the chain built by the script from the segment parameters.
    PinocchioChain,
    /// MuJoCo on the MJCF chain built by the script from the segment parameters.
    MujocoChain,
    /// Pinocchio on the chain below a free-flyer root joint (the moving pelvis).
    PinocchioFloatingChain,
    /// MuJoCo on the chain inside a free-joint body of negligible mass (the moving pelvis).
    MujocoFloatingChain,
    /// A model file (written by the caller into the batch's directory, see [`Batch::file`]).
    File(Box<BackendSpec>),
}

impl Oracle {
    /// The backend id used in the request and the result.
    pub fn id(&self) -> String {
        match self {
            Oracle::PinocchioChain => "pin-chain".into(),
            Oracle::MujocoChain => "mj-chain".into(),
            Oracle::PinocchioFloatingChain => "pin-chain-floating".into(),
            Oracle::MujocoFloatingChain => "mj-chain-floating".into(),
            Oracle::File(spec) => spec.id.clone(),
        }
    }

    fn spec(&self, model: &Model) -> BackendSpec {
        let chain = |engine: &str| BackendSpec {
            id: self.id(),
            engine: engine.into(),
            chain: Some(Chain::of_model(model)),
            floating_base: matches!(
                self,
                Oracle::PinocchioFloatingChain | Oracle::MujocoFloatingChain
            ),
            r_file_from_model: IDENTITY,
            r_link_from_segment: IDENTITY,
            ..BackendSpec::default()
        };
        match self {
            Oracle::PinocchioChain | Oracle::PinocchioFloatingChain => chain("pinocchio"),
            Oracle::MujocoChain | Oracle::MujocoFloatingChain => chain("mujoco"),
            Oracle::File(spec) => (**spec).clone(),
        }
    }
}

/// A load at a joint centre: (force N, moment N m), world frame.
pub type Wrench = (Vector3<f64>, Vector3<f64>);

/// One sample of an input batch.
#[derive(Clone, Debug)]
pub struct Sample {
    /// The state.
    pub state: State,
    /// Its external loads.
    pub forces: Vec<ExternalForce>,
    /// Applied torques for forward dynamics (N m).
    pub tau: Option<JointVector>,
}

/// Inputs of one oracle process; the model files of [`Oracle::File`] backends live in `dir`.
pub struct Batch<'a> {
    model: &'a Model,
    dir: TempDir,
    oracles: Vec<Oracle>,
    samples: Vec<Sample>,
    /// The pelvis motion of each sample (None: fixed), as long as `samples`.
    bases: Vec<Option<BaseMotion>>,
    compute: Vec<Quantity>,
    points: Vec<(usize, Vector3<f64>)>,
}

impl<'a> Batch<'a> {
    /// An empty batch for `model` computing `compute`.
    pub fn new(model: &'a Model, compute: &[Quantity]) -> Result<Batch<'a>> {
        Ok(Batch {
            model,
            dir: TempDir::new()?,
            oracles: Vec::new(),
            samples: Vec::new(),
            bases: Vec::new(),
            compute: compute.to_vec(),
            points: Vec::new(),
        })
    }

    /// The batch's temporary directory (model files go here).
    pub fn dir(&self) -> &TempDir {
        &self.dir
    }

    /// Adds an oracle backend.
    pub fn oracle(&mut self, o: Oracle) -> &mut Self {
        self.oracles.push(o);
        self
    }

    /// Writes `text` as `name` into the batch directory and adds a file backend for it.
    pub fn file(
        &mut self,
        mut spec: BackendSpec,
        name: &str,
        text: &str,
        is_mjcf: bool,
    ) -> Result<&mut Self> {
        let path = self.dir.write(name, text)?.display().to_string();
        if is_mjcf {
            spec.mjcf = Some(path)
        } else {
            spec.urdf = Some(path)
        }
        self.oracles.push(Oracle::File(Box::new(spec)));
        Ok(self)
    }

    /// Adds samples.
    pub fn samples(&mut self, samples: impl IntoIterator<Item = Sample>) -> &mut Self {
        self.samples.extend(samples);
        self.bases.resize(self.samples.len(), None);
        self
    }

    /// Adds samples with a moving pelvis (for [`Oracle::PinocchioFloatingChain`] and
    /// [`Oracle::MujocoFloatingChain`]; fixed-base backends ignore it).
    pub fn moving_samples(
        &mut self,
        samples: impl IntoIterator<Item = (Sample, BaseMotion)>,
    ) -> &mut Self {
        for (s, b) in samples {
            self.samples.push(s);
            self.bases.push(Some(b));
        }
        self
    }

    /// Adds states without loads.
    pub fn states(&mut self, states: &[State]) -> &mut Self {
        self.samples(states.iter().map(|s| Sample {
            state: s.clone(),
            forces: Vec::new(),
            tau: None,
        }))
    }

    /// Adds a body-fixed point (segment, anatomical-frame point) for [`Quantity::Points`].
    pub fn point(&mut self, segment: usize, point_m: Vector3<f64>) -> &mut Self {
        self.points.push((segment, point_m));
        self
    }

    /// The request file of this batch.
    pub fn request(&self) -> Request {
        let mut req = Request::new(&self.compute);
        req.backends = self.oracles.iter().map(|o| o.spec(self.model)).collect();
        req.states = self
            .samples
            .iter()
            .zip(&self.bases)
            .map(|(s, b)| StateSpec {
                base: b.as_ref().map(BaseSpec::from),
                ..StateSpec::new(&s.state, &s.forces, s.tau.as_ref())
            })
            .collect();
        req.points = self
            .points
            .iter()
            .map(|(k, p)| PointSpec {
                segment: SEGMENT_NAMES[*k].to_string(),
                point_m: (*p).into(),
            })
            .collect();
        req
    }

    /// Runs the oracle process and expands its results.
    pub fn run(&self) -> Result<Evaluation> {
        let result = run_in(&self.dir, &self.request())?;
        let mut backends = Vec::new();
        for o in &self.oracles {
            let id = o.id();
            let r = result
                .backends
                .get(&id)
                .ok_or_else(|| OracleError::Format {
                    path: self.dir.path().join("result.json"),
                    message: format!("no backend `{id}` in the result"),
                })?;
            backends.push(BackendEval::new(id, r, self.samples.len())?);
        }
        Ok(Evaluation {
            versions: result.versions,
            backends,
        })
    }
}

/// The results of a batch.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// Library versions reported by the oracle process.
    pub versions: std::collections::BTreeMap<String, String>,
    /// One entry per oracle, in the order added.
    pub backends: Vec<BackendEval>,
}

impl Evaluation {
    /// The results of one backend by id.
    pub fn backend(&self, id: &str) -> &BackendEval {
        self.backends
            .iter()
            .find(|b| b.id == id)
            .unwrap_or_else(|| panic!("no oracle backend `{id}`"))
    }
}

/// The results of one oracle backend, expanded to the 39 axes.
#[derive(Clone, Debug)]
pub struct BackendEval {
    /// Backend id.
    pub id: String,
    /// Engine (`pinocchio`, `mujoco`).
    pub engine: String,
    /// Zero-based axis of each engine coordinate.
    pub coord_axes: Vec<usize>,
    /// Axes that are coordinates of the engine; the vectors below are 0 elsewhere.
    pub present: [bool; NUM_AXES],
    /// The engine's gravity in the model frame (m/s^2).
    pub gravity_m_s2: Vector3<f64>,
    /// Equality constraints in the MuJoCo model (disabled during evaluation).
    pub equality_constraints: usize,
    /// One per sample.
    pub samples: Vec<SampleEval>,
}

/// Oracle results of one sample; `None` where not requested. Vectors and matrices are indexed
/// by axis (zero where the axis is not an engine coordinate), except `reduced_*`, which are per
/// engine coordinate (for reduced models, e.g. Pinocchio with mimic=True).
#[derive(Clone, Debug, Default)]
pub struct SampleEval {
    /// Torques (N m).
    pub tau: Option<JointVector>,
    /// Torques per engine coordinate (N m).
    pub reduced_tau: Option<DVector<f64>>,
    /// M(q) (kg m^2).
    pub m: Option<JointMatrix>,
    /// Pinocchio's Coriolis matrix C(q, qd).
    pub c: Option<JointMatrix>,
    /// C(q, qd) qd (N m).
    pub c_qd: Option<JointVector>,
    /// G(q) (N m).
    pub g: Option<JointVector>,
    /// Kinetic energy (J).
    pub kinetic_j: Option<f64>,
    /// Potential energy (J), -sum m g . c about the file's world origin.
    pub potential_j: Option<f64>,
    /// Forward-dynamics accelerations (rad/s^2).
    pub qdd: Option<JointVector>,
    /// (force N, moment N m about the joint centre), model world axes, per segment.
    pub joint_forces: Option<[Option<Wrench>; NUM_SEGMENTS]>,
    /// (world position m, Jacobian) of each batch point.
    pub points: Option<Vec<(Vector3<f64>, Jacobian)>>,
    /// Pinocchio's computeRNEADerivatives: (∂τ/∂q, ∂τ/∂v, ∂τ/∂a).
    pub rnea_derivatives: Option<[JointMatrix; 3]>,
    /// Floating-base Pinocchio: (force N, moment N m about the L5-PV joint centre) that the
    /// pelvis exerts on L5, pelvis axes (rnea's 6 base entries).
    pub base_wrench: Option<Wrench>,
}

impl BackendEval {
    fn new(id: String, r: &BackendResult, n_samples: usize) -> Result<BackendEval> {
        let bad = |message: String| OracleError::Format {
            path: "result.json".into(),
            message,
        };
        if r.states.len() != n_samples {
            return Err(bad(format!(
                "backend `{id}`: {} states, expected {n_samples}",
                r.states.len()
            )));
        }
        let mut present = [false; NUM_AXES];
        for &a in &r.coord_axes {
            if a >= NUM_AXES {
                return Err(bad(format!("backend `{id}`: axis {a}")));
            }
            present[a] = true;
        }
        let samples = r.states.iter().map(|s| expand(&r.coord_axes, s)).collect();
        Ok(BackendEval {
            id,
            engine: r.engine.clone(),
            coord_axes: r.coord_axes.clone(),
            present,
            gravity_m_s2: Vector3::from(r.gravity_m_s2),
            equality_constraints: r.equality_constraints,
            samples,
        })
    }

    /// The torques of every sample (panics if not computed).
    pub fn taus(&self) -> Vec<JointVector> {
        self.samples
            .iter()
            .map(|s| s.tau.expect("tau was computed"))
            .collect()
    }
}

fn vec39(axes: &[usize], v: &[f64]) -> JointVector {
    let mut out = JointVector::zeros();
    for (a, x) in axes.iter().zip(v) {
        out[*a] = *x;
    }
    out
}

fn mat39(axes: &[usize], m: &[Vec<f64>]) -> JointMatrix {
    let mut out = JointMatrix::zeros();
    for (r, row) in axes.iter().zip(m) {
        for (c, x) in axes.iter().zip(row) {
            out[(*r, *c)] = *x;
        }
    }
    out
}

fn expand(axes: &[usize], s: &StateResult) -> SampleEval {
    SampleEval {
        tau: s.tau.as_ref().map(|v| vec39(axes, v)),
        reduced_tau: s.tau.as_ref().map(|v| DVector::from_column_slice(v)),
        m: s.m.as_ref().map(|m| mat39(axes, m)),
        c: s.c.as_ref().map(|m| mat39(axes, m)),
        c_qd: s.c_qd.as_ref().map(|v| vec39(axes, v)),
        g: s.g.as_ref().map(|v| vec39(axes, v)),
        kinetic_j: s.kinetic_j,
        potential_j: s.potential_j,
        qdd: s.qdd.as_ref().map(|v| vec39(axes, v)),
        rnea_derivatives: match (&s.dtau_dq, &s.dtau_dv, &s.dtau_da) {
            (Some(q), Some(v), Some(a)) => Some([mat39(axes, q), mat39(axes, v), mat39(axes, a)]),
            _ => None,
        },
        joint_forces: s.joint_forces.as_ref().map(|loads| {
            std::array::from_fn(|k| {
                loads
                    .get(k)
                    .cloned()
                    .flatten()
                    .map(|l| (Vector3::from(l.force_n), Vector3::from(l.moment_n_m)))
            })
        }),
        base_wrench: s.base_wrench.map(|w| {
            (
                Vector3::new(w[0], w[1], w[2]),
                Vector3::new(w[3], w[4], w[5]),
            )
        }),
        points: s.points.as_ref().map(|ps| {
            ps.iter()
                .map(|p| {
                    let rows = DMatrix::from_fn(6, axes.len(), |r, c| p.jacobian[r][c]);
                    let mut jac = Jacobian::zeros();
                    for (c, a) in axes.iter().enumerate() {
                        jac.set_column(*a, &rows.column(c));
                    }
                    (Vector3::from(p.position_m), jac)
                })
                .collect()
        }),
    }
}
