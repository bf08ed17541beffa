//! Compares a rendering with a reference picture of the same size:
//! `compare OURS.png REFERENCE.png R G B` (the scene's background colour, 0..1).
//!
//! Prints the fraction of pixels classified differently as object or background (a pixel is
//! background when every channel is within 2 of the background's 8-bit value in that picture's
//! own quantisation), and the mean absolute colour difference per channel (0..255) over all
//! pixels and over the pixels that both pictures call object.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let ours = image::open(&a[1]).expect("ours").to_rgb8();
    let theirs = image::open(&a[2]).expect("reference").to_rgb8();
    assert_eq!(ours.dimensions(), theirs.dimensions(), "sizes differ");
    let bg: Vec<f64> = a[3..6].iter().map(|s| s.parse().expect("number")).collect();
    // Both quantisations of the background (ours and RTrace's are the same: round(256 v)).
    let q = |v: f64| ((v * 256.0).round().min(255.0)) as i32;
    let bgq = [q(bg[0]), q(bg[1]), q(bg[2])];
    let is_bg = |p: &image::Rgb<u8>| (0..3).all(|k| (p[k] as i32 - bgq[k]).abs() <= 2);
    let (mut differ, mut n, mut sum_all, mut sum_obj, mut n_obj) = (0u64, 0u64, 0f64, 0f64, 0u64);
    for (p, r) in ours.pixels().zip(theirs.pixels()) {
        n += 1;
        let (bp, br) = (is_bg(p), is_bg(r));
        if bp != br {
            differ += 1;
        }
        let d: f64 = (0..3)
            .map(|k| (p[k] as f64 - r[k] as f64).abs())
            .sum::<f64>()
            / 3.0;
        sum_all += d;
        if !bp && !br {
            sum_obj += d;
            n_obj += 1;
        }
    }
    println!(
        "silhouette_mismatch={:.4} ({} of {} pixels) mean_abs_diff_all={:.2} mean_abs_diff_objects={:.2} (0..255)",
        differ as f64 / n as f64,
        differ,
        n,
        sum_all / n as f64,
        sum_obj / n_obj.max(1) as f64
    );
}
