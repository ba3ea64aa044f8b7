//! What the route planner remembers: the obstacle circles seen over the last `keep_s` seconds
//! (Nav2's global costmap to the obstacle layer's local one). The obstacle layer publishes what
//! the lasers see now within `d_max` (what the NMPC needs); a route needs more: a dead end seen
//! 3 m back, the far side of an obstacle that the robot's own approach hides again. Planning on
//! the live circles alone, re-plans dither between two ways round (measured on the corridor and
//! the random fields in tests/route_scans.rs); on this memory they settle.

use super::{RouteError, RouteSettingsError};

/// Settings of [`ObstacleMemory`].
#[derive(Debug, Clone, PartialEq)]
pub struct MemorySettings {
    /// A circle not seen again for this long is forgotten (s). Allowed: finite, > 0.
    pub keep_s: f64,
    /// A circle seen within this distance of a remembered one (centres, same radius within it
    /// too) replaces it (m); farther ones are both kept. Allowed: finite, >= 0.
    pub merge_m: f64,
    /// At most this many circles are remembered (the oldest go first). Allowed: >= 1.
    pub max_circles: usize,
}

impl Default for MemorySettings {
    fn default() -> Self {
        Self {
            keep_s: 10.0,
            merge_m: 0.05,
            max_circles: 400,
        }
    }
}

impl MemorySettings {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), RouteSettingsError> {
        if !(self.keep_s.is_finite() && self.keep_s > 0.0) {
            return Err(RouteSettingsError {
                field: "keep_s",
                value: self.keep_s,
                allowed: "finite, > 0",
            });
        }
        if !(self.merge_m.is_finite() && self.merge_m >= 0.0) {
            return Err(RouteSettingsError {
                field: "merge_m",
                value: self.merge_m,
                allowed: "finite, >= 0",
            });
        }
        if self.max_circles < 1 {
            return Err(RouteSettingsError {
                field: "max_circles",
                value: self.max_circles as f64,
                allowed: ">= 1",
            });
        }
        Ok(())
    }
}

/// The circles seen recently, each with when it was last seen.
#[derive(Debug, Clone)]
pub struct ObstacleMemory {
    settings: MemorySettings,
    entries: Vec<([f64; 3], f64)>,
}

impl ObstacleMemory {
    /// An empty memory with validated settings.
    pub fn new(settings: MemorySettings) -> Result<Self, RouteSettingsError> {
        settings.validate()?;
        Ok(Self {
            settings,
            entries: Vec::new(),
        })
    }

    /// Adds the circles `[x, y, r]` seen at `now_s` with the robot at `robot` (footprint radius
    /// `robot_radius_m`): each replaces the remembered ones within `merge_m`; remembered circles
    /// older than `keep_s` (or from more than `keep_s` in the future: a clock reset) go, and so do
    /// remembered circles the robot's footprint now overlaps (the robot stands there: whatever
    /// was seen there has moved). On a non-finite value nothing changes.
    pub fn update(
        &mut self,
        now_s: f64,
        robot: [f64; 2],
        robot_radius_m: f64,
        seen: &[[f64; 3]],
    ) -> Result<(), RouteError> {
        if !(now_s.is_finite() && robot.iter().all(|v| v.is_finite()) && robot_radius_m.is_finite()) {
            return Err(RouteError::InvalidInput(format!(
                "memory update at t = {now_s} s, robot {robot:?}, radius {robot_radius_m} is not finite"
            )));
        }
        if let Some((i, c)) = seen
            .iter()
            .enumerate()
            .find(|(_, c)| !c.iter().all(|v| v.is_finite()) || c[2] < 0.0)
        {
            return Err(RouteError::InvalidInput(format!(
                "seen obstacle {i} {c:?} is not finite or has a negative radius"
            )));
        }
        let keep = self.settings.keep_s;
        let merge2 = self.settings.merge_m * self.settings.merge_m;
        self.entries.retain(|(c, t)| {
            let dx = c[0] - robot[0];
            let dy = c[1] - robot[1];
            let reach = c[2] + robot_radius_m;
            (now_s - t).abs() <= keep && dx * dx + dy * dy >= reach * reach
        });
        for s in seen {
            self.entries.retain(|(c, _)| {
                let (dx, dy) = (c[0] - s[0], c[1] - s[1]);
                dx * dx + dy * dy > merge2 || (c[2] - s[2]).abs() > self.settings.merge_m
            });
            self.entries.push((*s, now_s));
        }
        let max = self.settings.max_circles;
        if self.entries.len() > max {
            self.entries.sort_by(|a, b| b.1.total_cmp(&a.1));
            self.entries.truncate(max);
        }
        Ok(())
    }

    /// The remembered circles `[x, y, r]`.
    pub fn circles(&self) -> Vec<[f64; 3]> {
        self.entries.iter().map(|(c, _)| *c).collect()
    }

    /// Circles remembered.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether nothing is remembered.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Forgets everything (ClearEntireCostmap).
    pub fn clear(&mut self) {
        self.entries.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remembers_merges_forgets_and_clears_under_the_robot() {
        let mut m = ObstacleMemory::new(MemorySettings::default()).expect("settings");
        m.update(0.0, [0.0, 0.0], 0.2, &[[2.0, 0.0, 0.2], [3.0, 0.0, 0.2]])
            .expect("finite");
        // seen again 3 cm off: replaced, not doubled; a new one added
        m.update(1.0, [0.0, 0.0], 0.2, &[[2.03, 0.0, 0.2], [0.0, 3.0, 0.2]])
            .expect("finite");
        assert_eq!(m.len(), 3);
        assert!(m.circles().contains(&[2.03, 0.0, 0.2]));
        // out of view for longer than keep_s: gone
        m.update(10.5, [0.0, 0.0], 0.2, &[]).expect("finite");
        assert_eq!(m.circles(), vec![[2.03, 0.0, 0.2], [0.0, 3.0, 0.2]]);
        // the robot drives onto where a circle was: it is forgotten
        m.update(10.6, [0.0, 2.7], 0.2, &[]).expect("finite");
        assert_eq!(m.circles(), vec![[2.03, 0.0, 0.2]]);
        assert!(m.update(11.0, [f64::NAN, 0.0], 0.2, &[]).is_err());
        assert!(m.update(11.0, [0.0, 0.0], 0.2, &[[0.0, 0.0, -1.0]]).is_err());
        assert_eq!(m.len(), 1);
        m.clear();
        assert!(m.is_empty());
    }

    #[test]
    fn the_oldest_go_beyond_the_bound() {
        let s = MemorySettings {
            max_circles: 2,
            ..MemorySettings::default()
        };
        let mut m = ObstacleMemory::new(s).expect("settings");
        for k in 0..4 {
            m.update(k as f64, [0.0, 0.0], 0.2, &[[5.0 + k as f64, 0.0, 0.2]])
                .expect("finite");
        }
        assert_eq!(m.circles(), vec![[8.0, 0.0, 0.2], [7.0, 0.0, 0.2]]);
        let bad = MemorySettings {
            keep_s: 0.0,
            ..MemorySettings::default()
        };
        assert!(ObstacleMemory::new(bad).is_err());
    }
}
