//! The affine lesson's exercises: a stack's matrix, a point's image, and
//! which order of T and R a picture shows.

use super::super::trig::cos_sin_deg;
use super::super::{
    Answer, AnswerForm, Choice, Diagnosis, Given, GivenValue, NumbersForm, Off, SplitMix64,
    Tolerance,
};
use super::{Task, first, small_vector};
use crate::affine;
use crate::spec::{TransformFactor, TransformSpec};
use glam::{DMat3, DMat4, DVec3, DVec4};

/// The matrix of a factor, with the square-root trigonometry.
fn factor_matrix(factor: &TransformFactor) -> DMat4 {
    let turn = |deg: f64, make: fn(f64, f64) -> DMat3| {
        let (c, s) = cos_sin_deg(deg);
        DMat4::from_mat3(make(c, s))
    };
    match *factor {
        TransformFactor::Translate(d) => affine::translation(d),
        TransformFactor::Scale(s) => affine::scale(s),
        TransformFactor::ShearZ(dx, dy) => affine::shear_z(dx, dy),
        TransformFactor::ShearX(dy, dz) => affine::shear_x(dy, dz),
        TransformFactor::ShearY(dx, dz) => affine::shear_y(dx, dz),
        TransformFactor::RotX(deg) => turn(deg, |c, s| {
            DMat3::from_cols(DVec3::X, DVec3::new(0.0, c, s), DVec3::new(0.0, -s, c))
        }),
        TransformFactor::RotY(deg) => turn(deg, |c, s| {
            DMat3::from_cols(DVec3::new(c, 0.0, -s), DVec3::Y, DVec3::new(s, 0.0, c))
        }),
        TransformFactor::RotZ(deg) => turn(deg, |c, s| {
            DMat3::from_cols(DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0), DVec3::Z)
        }),
        // The affine exercises draw no general rotations.
        TransformFactor::Rotation(_) => DMat4::IDENTITY,
    }
}

/// The product of `factors` in written order.
fn product<'a>(factors: impl IntoIterator<Item = &'a TransformFactor>) -> DMat4 {
    factors
        .into_iter()
        .fold(DMat4::IDENTITY, |m, f| m * factor_matrix(f))
}

/// 16 numbers row by row.
fn rows4(m: &DMat4) -> Vec<f64> {
    (0..4).flat_map(|r| m.row(r).to_array()).collect()
}

/// Angles of the affine rotations.
const ANGLES: [f64; 8] = [30.0, 45.0, 60.0, 90.0, -30.0, -45.0, -60.0, -90.0];

/// A rotation about x, y or z.
fn draw_rotation(rng: &mut SplitMix64) -> TransformFactor {
    let angle = rng.pick(&ANGLES);
    match rng.below(3) {
        0 => TransformFactor::RotX(angle),
        1 => TransformFactor::RotY(angle),
        _ => TransformFactor::RotZ(angle),
    }
}

/// A factor of kind `kind`: 0 translate, 1 rotate, 2 scale, 3 shear z.
fn draw_factor(rng: &mut SplitMix64, kind: usize) -> TransformFactor {
    match kind {
        0 => TransformFactor::Translate(small_vector(rng, -3, 3)),
        1 => draw_rotation(rng),
        2 => {
            let sizes = [0.5, 1.0, 2.0, 3.0];
            let s = DVec3::new(rng.pick(&sizes), rng.pick(&sizes), rng.pick(&sizes));
            TransformFactor::Scale(if s == DVec3::ONE {
                DVec3::new(2.0, 1.0, 1.0)
            } else {
                s
            })
        }
        _ => {
            let parts = [-1.0, 0.5, 1.0, 2.0];
            TransformFactor::ShearZ(rng.pick(&parts), rng.pick(&parts))
        }
    }
}

/// Two or three factors of different kinds, in a drawn order; a
/// translation among them when `translate` is set.
fn draw_stack(rng: &mut SplitMix64, count: usize, translate: bool) -> Vec<TransformFactor> {
    let mut kinds = vec![0, 1, 2, 3];
    if translate {
        kinds.remove(0);
    }
    let mut chosen = Vec::new();
    if translate {
        chosen.push(0);
    }
    while chosen.len() < count {
        chosen.push(kinds.remove(rng.below(kinds.len())));
    }
    // Shuffle (Fisher–Yates) so that the translation is not always first.
    for i in (1..chosen.len()).rev() {
        chosen.swap(i, rng.below(i + 1));
    }
    chosen
        .into_iter()
        .map(|kind| draw_factor(rng, kind))
        .collect()
}

/// `affine-matrix`: the 4 × 4 matrix of a stack.
#[derive(Debug)]
pub(crate) struct AffineMatrix {
    factors: Vec<TransformFactor>,
}

impl AffineMatrix {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let count = 2 + rng.below(2);
        Self {
            factors: draw_stack(rng, count, false),
        }
    }

    /// The products of the factors in every other order.
    fn reorderings(&self) -> Vec<DMat4> {
        let n = self.factors.len();
        let orders: &[&[usize]] = if n == 2 {
            &[&[1, 0]]
        } else {
            &[&[2, 1, 0], &[1, 0, 2], &[0, 2, 1], &[1, 2, 0], &[2, 0, 1]]
        };
        orders
            .iter()
            .map(|order| product(order.iter().map(|&i| &self.factors[i])))
            .collect()
    }
}

impl Task for AffineMatrix {
    fn given(&self) -> Vec<Given> {
        vec![Given::new(
            "stack",
            GivenValue::Stack(TransformSpec(self.factors.clone())),
        )]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Matrix4)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(rows4(&product(&self.factors)))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        if tolerance.numbers(a, self.expected().numbers()) {
            return Ok(());
        }
        let reordered = self
            .reorderings()
            .iter()
            .any(|m| tolerance.numbers(a, &rows4(m)));
        Err(first([(reordered, Diagnosis::Order)]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let reversed = product(self.factors.iter().rev());
        vec![(Diagnosis::Order, Answer::Numbers(rows4(&reversed)))]
    }
}

/// `affine-point`: the image of a point (w = 1) or a direction (w = 0).
#[derive(Debug)]
pub(crate) struct AffinePoint {
    factors: Vec<TransformFactor>,
    vector: DVec3,
    is_point: bool,
}

impl AffinePoint {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let is_point = rng.coin();
        // A direction ignores the translation, so it needs two more factors
        // for their order to show.
        let count = if is_point { 2 + rng.below(2) } else { 3 };
        Self {
            factors: draw_stack(rng, count, true),
            vector: small_vector(rng, -2, 2),
            is_point,
        }
    }

    fn image(&self, m: &DMat4, w: f64) -> Vec<f64> {
        (*m * DVec4::new(self.vector.x, self.vector.y, self.vector.z, w))
            .truncate()
            .to_array()
            .to_vec()
    }

    fn w(&self) -> f64 {
        if self.is_point { 1.0 } else { 0.0 }
    }
}

impl Task for AffinePoint {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new(
                "stack",
                GivenValue::Stack(TransformSpec(self.factors.clone())),
            ),
            Given::new(
                if self.is_point { "p" } else { "d" },
                GivenValue::Vector(self.vector),
            ),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Numbers(NumbersForm::Vector)
    }

    fn expected(&self) -> Answer {
        Answer::Numbers(self.image(&product(&self.factors), self.w()))
    }

    fn judge(&self, answer: &Answer, tolerance: &Tolerance) -> Result<(), Diagnosis> {
        let a = answer.numbers();
        let m = product(&self.factors);
        if tolerance.numbers(a, &self.image(&m, self.w())) {
            return Ok(());
        }
        let reversed = product(self.factors.iter().rev());
        Err(first([
            (
                tolerance.numbers(a, &self.image(&reversed, self.w())),
                Diagnosis::Order,
            ),
            (
                tolerance.numbers(a, &self.image(&m, 1.0 - self.w())),
                Diagnosis::W {
                    as_direction: self.is_point,
                },
            ),
        ]))
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        let m = product(&self.factors);
        let reversed = product(self.factors.iter().rev());
        vec![
            (
                Diagnosis::Order,
                Answer::Numbers(self.image(&reversed, self.w())),
            ),
            (
                Diagnosis::W {
                    as_direction: self.is_point,
                },
                Answer::Numbers(self.image(&m, 1.0 - self.w())),
            ),
        ]
    }
}

/// T · R or R · T: the choices of `affine-order`.
pub(crate) const ORDER_CHOICES: &[Choice] = &[
    Choice {
        id: "TR",
        aliases: &["T R", "translate after rotate"],
    },
    Choice {
        id: "RT",
        aliases: &["R T", "rotate after translate"],
    },
];

/// `affine-order`: which product of a translation and a rotation the
/// picture (the object's origin, drawn where the product puts it) shows.
#[derive(Debug)]
pub(crate) struct AffineOrder {
    translate: TransformFactor,
    rotate: TransformFactor,
    /// Index into [`ORDER_CHOICES`] of the product drawn.
    drawn: usize,
}

impl AffineOrder {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        Self {
            translate: TransformFactor::Translate(small_vector(rng, -2, 2)),
            rotate: draw_rotation(rng),
            drawn: rng.below(2),
        }
    }

    /// The product with index `choice`.
    fn product_of(&self, choice: usize) -> DMat4 {
        if choice == 0 {
            factor_matrix(&self.translate) * factor_matrix(&self.rotate)
        } else {
            factor_matrix(&self.rotate) * factor_matrix(&self.translate)
        }
    }

    /// The drawn product: the picture's transform.
    pub fn drawn_matrix(&self) -> DMat4 {
        self.product_of(self.drawn)
    }
}

impl Task for AffineOrder {
    fn given(&self) -> Vec<Given> {
        vec![
            Given::new("T", GivenValue::Factor(self.translate)),
            Given::new("R", GivenValue::Factor(self.rotate)),
            Given::new(
                "origin",
                GivenValue::Vector(self.drawn_matrix().w_axis.truncate()),
            ),
        ]
    }

    fn form(&self) -> AnswerForm {
        AnswerForm::Choice(ORDER_CHOICES)
    }

    fn expected(&self) -> Answer {
        Answer::Choice(self.drawn)
    }

    fn judge(&self, answer: &Answer, _: &Tolerance) -> Result<(), Diagnosis> {
        super::judge_choice(answer, self.drawn, |_| Diagnosis::Order)
    }

    fn mistakes(&self) -> Vec<(Diagnosis, Answer)> {
        super::other_choices(ORDER_CHOICES.len(), self.drawn, |_| Diagnosis::Order)
    }

    fn off(&self, _: &Answer) -> Option<Off> {
        None
    }

    fn picture(&self) -> Option<super::super::Picture> {
        Some(super::super::Picture::Placed(self.drawn_matrix()))
    }

    fn well_posed(&self) -> bool {
        // The two products put the origin at t and at R t: far apart.
        let (a, b) = (self.product_of(0).w_axis, self.product_of(1).w_axis);
        (a - b).length() > 1.0
    }
}
