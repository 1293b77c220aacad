//! stub
use super::{Problem, Segment};
use crate::error::{Error, Result};
pub fn solve_problem(_p: &Problem) -> Result<Vec<Segment>> { Err(Error::numerical("todo")) }
