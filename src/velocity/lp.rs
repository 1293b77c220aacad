//! stub
use super::{Problem, Segment, VelocityRequest};
use crate::error::{Error, Result};
#[derive(Debug, Clone, PartialEq)]
pub struct LpReport { pub tf: f64, pub segments: Vec<Segment> }
pub struct LpOptions {}
impl LpOptions { pub fn from_request(_r: &VelocityRequest) -> Result<Self> { Ok(Self {}) } }
pub fn solve_problem(_p: &Problem, _o: &LpOptions) -> Result<LpReport> { Err(Error::numerical("todo")) }
