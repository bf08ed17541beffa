//! The pinhole camera of an SFF view: eye, look point, up vector and two **half** view angles.

use glam::DVec3;

use crate::geometry::Ray;

/// A pinhole camera. The horizontal half angle spans half the image width and the vertical
/// one half the height, whatever the image size (as in RTrace: a 30 30 view rendered at 640x480
/// stretches the picture horizontally).
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    eye: DVec3,
    /// Unit gaze direction.
    forward: DVec3,
    /// Right vector scaled by tan(half horizontal angle).
    right: DVec3,
    /// Up vector scaled by tan(half vertical angle).
    up: DVec3,
}

/// The screen coordinate in [-1, 1] (left to right) of image column position `x` (pixels).
#[inline]
pub fn screen_x(x: f64, width: u32) -> f64 {
    2.0 * x / width as f64 - 1.0
}

/// The screen coordinate in [-1, 1] (bottom to top) of image row position `y` (pixels, down).
#[inline]
pub fn screen_y(y: f64, height: u32) -> f64 {
    1.0 - 2.0 * y / height as f64
}

impl Camera {
    /// Creates a camera; `None` when the gaze is null, parallel to `up`, or an angle is outside
    /// (0°, 90°).
    pub fn new(
        eye: DVec3,
        look: DVec3,
        up: DVec3,
        half_h_deg: f64,
        half_v_deg: f64,
    ) -> Option<Self> {
        let forward = (look - eye).try_normalize()?;
        let right = forward.cross(up).try_normalize()?;
        let true_up = right.cross(forward);
        let ok = |a: f64| a > 0.0 && a < 90.0;
        if !ok(half_h_deg) || !ok(half_v_deg) {
            return None;
        }
        Some(Camera {
            eye,
            forward,
            right: right * half_h_deg.to_radians().tan(),
            up: true_up * half_v_deg.to_radians().tan(),
        })
    }

    /// The eye point.
    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    /// Unit gaze direction.
    pub fn forward(&self) -> DVec3 {
        self.forward
    }

    /// The primary ray through image point (x, y) in pixels, x right and y down, (0, 0) the
    /// top-left corner of the image and (width, height) the bottom-right one.
    #[inline]
    pub fn ray(&self, x: f64, y: f64, width: u32, height: u32) -> Ray {
        self.ray_through(screen_x(x, width), screen_y(y, height))
    }

    /// The primary ray through screen point (sx, sy) in [-1, 1]² (x right, y up); see
    /// [`screen_x`] and [`screen_y`].
    #[inline]
    pub fn ray_through(&self, sx: f64, sy: f64) -> Ray {
        Ray::new(self.eye, self.forward + self.right * sx + self.up * sy)
    }

    /// The image point (pixels, x right, y down) where a world point appears; `None` behind the
    /// eye. The inverse of [`Camera::ray`].
    pub fn project(&self, p: DVec3, width: u32, height: u32) -> Option<(f64, f64)> {
        let d = p - self.eye;
        let z = d.dot(self.forward);
        if z <= 0.0 {
            return None;
        }
        let sx = d.dot(self.right) / (z * self.right.length_squared());
        let sy = d.dot(self.up) / (z * self.up.length_squared());
        Some((
            (sx + 1.0) * 0.5 * width as f64,
            (1.0 - sy) * 0.5 * height as f64,
        ))
    }

    /// The eye ray `ray` (from the eye) through a thin lens: it starts at the lens point
    /// `(u, v)` of the unit disc, scaled by `aperture` times the field's size at `focus`, and
    /// passes through the point `ray` reaches at distance `focus` along its unit direction.
    pub fn lens_ray(&self, ray: &Ray, u: f64, v: f64, aperture: f64, focus: f64) -> Ray {
        let d = ray.dir.normalize();
        let offset = (self.right * u + self.up * v) * (2.0 * aperture * focus);
        Ray::new(self.eye + offset, (d * focus - offset).normalize())
    }

    /// The diagonal of one pixel, world units, on the plane at `distance` from the eye, in a
    /// `width × height` picture (RTrace's pixel distance, which decides area lights' sample
    /// counts).
    pub fn pixel_diagonal(&self, distance: f64, width: u32, height: u32) -> f64 {
        let ox = 2.0 * self.right.length() / width as f64;
        let oy = 2.0 * self.up.length() / height as f64;
        distance * (ox * ox + oy * oy).sqrt()
    }

    /// The image height that gives square pixels for a width (from the ratio of the tangents of
    /// the half angles).
    pub fn natural_height(&self, width: u32) -> u32 {
        let r = self.up.length() / self.right.length();
        ((width as f64 * r).round() as u32).max(1)
    }

    /// The image width that gives square pixels for a height.
    pub fn natural_width(&self, height: u32) -> u32 {
        let r = self.right.length() / self.up.length();
        ((height as f64 * r).round() as u32).max(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_ray_is_the_gaze_and_corners_span_the_half_angles() {
        let c = Camera::new(DVec3::ZERO, DVec3::NEG_Z, DVec3::Y, 30.0, 20.0).unwrap();
        let r = c.ray(50.0, 50.0, 100, 100);
        assert!((r.dir.normalize() - DVec3::NEG_Z).length() < 1e-15);
        let r = c.ray(100.0, 50.0, 100, 100);
        let angle = r.dir.angle_between(DVec3::NEG_Z).to_degrees();
        assert!((angle - 30.0).abs() < 1e-9);
        assert!(r.dir.x > 0.0, "right is +x for a -z gaze with y up");
        let r = c.ray(50.0, 0.0, 100, 100);
        assert!((r.dir.angle_between(DVec3::NEG_Z).to_degrees() - 20.0).abs() < 1e-9);
        assert!(r.dir.y > 0.0);
        let p = c.ray(17.0, 83.0, 100, 100).at(3.0);
        let (x, y) = c.project(p, 100, 100).unwrap();
        assert!((x - 17.0).abs() < 1e-9 && (y - 83.0).abs() < 1e-9);
    }
}
