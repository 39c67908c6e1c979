//! Optical event bits stored in `segments.events`, `rays.events` and `rays.terminal`.
//!
//! Several events can happen at one vertex (a refraction that also registers on a
//! detector), so an event set is a `u32` bit set, one bit per [`Event`]. The bit numbers
//! are part of the format: they never change meaning within a major version.

/// One optical event. `Event::X.bit()` is its mask in an event set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Event {
    /// The vertex is the ray's start on its light source.
    Emitted = 0,
    /// Specular (mirror or Fresnel) reflection.
    SpecularReflection = 1,
    /// Diffuse reflection (scatter back into the incident side).
    DiffuseReflection = 2,
    /// Specular transmission through an interface (refraction, Snell's law).
    Refraction = 3,
    /// Diffuse transmission (scatter into the far side).
    DiffuseTransmission = 4,
    /// Total internal reflection: reflection with no transmitted wave.
    TotalInternalReflection = 5,
    /// Absorbed at a surface: the ray ends here.
    SurfaceAbsorption = 6,
    /// Absorbed inside a medium (Beer-Lambert): the ray ends here.
    BulkAbsorption = 7,
    /// Registered on a virtual detector at this vertex or on the segment that starts here.
    Detected = 8,
    /// Left the scene: the vertex is on the scene's bounding sphere and the stored normal
    /// is the exit direction.
    LeftScene = 9,
    /// Cut by the path-length (vertex count) cap.
    PathLimit = 10,
    /// Ended by Russian roulette.
    Roulette = 11,
    /// At this refraction the ray's colour collapsed to a single wavelength (dispersion).
    Dispersion = 12,
    /// The ray survived Russian roulette here and its flux weight was raised.
    RouletteSurvived = 13,
    /// Passed through a transparent detector or a non-interacting surface unchanged.
    PassedThrough = 14,
}

impl Event {
    /// Every event, in bit order.
    pub const ALL: [Event; 15] = [
        Event::Emitted,
        Event::SpecularReflection,
        Event::DiffuseReflection,
        Event::Refraction,
        Event::DiffuseTransmission,
        Event::TotalInternalReflection,
        Event::SurfaceAbsorption,
        Event::BulkAbsorption,
        Event::Detected,
        Event::LeftScene,
        Event::PathLimit,
        Event::Roulette,
        Event::Dispersion,
        Event::RouletteSurvived,
        Event::PassedThrough,
    ];

    /// Events that end a ray; the terminal vertex carries exactly one of them.
    pub const TERMINAL: u32 = Event::SurfaceAbsorption.bit()
        | Event::BulkAbsorption.bit()
        | Event::LeftScene.bit()
        | Event::PathLimit.bit()
        | Event::Roulette.bit();

    /// The event's mask in an event set.
    pub const fn bit(self) -> u32 {
        1 << (self as u8)
    }

    /// The name used in criteria, SQL helpers and reports.
    pub const fn name(self) -> &'static str {
        match self {
            Event::Emitted => "emitted",
            Event::SpecularReflection => "specular",
            Event::DiffuseReflection => "diffuse",
            Event::Refraction => "refraction",
            Event::DiffuseTransmission => "diffuse_transmission",
            Event::TotalInternalReflection => "tir",
            Event::SurfaceAbsorption => "absorbed",
            Event::BulkAbsorption => "bulk_absorbed",
            Event::Detected => "detected",
            Event::LeftScene => "left",
            Event::PathLimit => "path_limit",
            Event::Roulette => "roulette",
            Event::Dispersion => "dispersion",
            Event::RouletteSurvived => "roulette_survived",
            Event::PassedThrough => "passed",
        }
    }

    /// The event with this name, if any.
    pub fn from_name(name: &str) -> Option<Event> {
        Event::ALL.into_iter().find(|e| e.name() == name)
    }
}

/// The bit of the event called `name`, among the events in `allowed`; otherwise the
/// "unknown {kind} `name`; did you mean ..." message (criteria and SQL helpers share it).
pub fn event_bit(name: &str, allowed: u32, kind: &str) -> Result<u32, String> {
    match Event::from_name(name).filter(|e| e.bit() & allowed != 0) {
        Some(e) => Ok(e.bit()),
        None => {
            let known: Vec<&str> = Event::ALL
                .into_iter()
                .filter(|e| e.bit() & allowed != 0)
                .map(Event::name)
                .collect();
            Err(crate::names::unknown(kind, name, &known))
        }
    }
}

/// Names of the events set in `bits`, in bit order.
pub fn event_names(bits: u32) -> Vec<&'static str> {
    Event::ALL
        .into_iter()
        .filter(|e| bits & e.bit() != 0)
        .map(Event::name)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_are_distinct_and_named_uniquely() {
        let mut seen = 0u32;
        for e in Event::ALL {
            assert_eq!(seen & e.bit(), 0, "{e:?} reuses a bit");
            seen |= e.bit();
            assert_eq!(Event::from_name(e.name()), Some(e));
        }
        assert_eq!(
            event_names(Event::Refraction.bit() | Event::Detected.bit()),
            ["refraction", "detected"]
        );
    }
}
