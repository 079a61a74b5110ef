//! Physical models of MODEL.md, one small module each.

/// Mars surface gravity (MODEL.md §1, Eq. 4.1).
pub const G0_MPS2: f64 = 3.7176;
