//! Development aid for looking at PNGs:
//! `probe IMAGE x,y [x,y ...]` prints pixel values;
//! `probe IMAGE crop X Y W H SCALE OUT.png` writes an enlarged crop.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let img = image::open(&args[1]).expect("image").to_rgb8();
    if args.get(2).map(String::as_str) == Some("crop") {
        let n = |i: usize| args[i].parse::<u32>().expect("number");
        let (x, y, w, h, s) = (n(3), n(4), n(5), n(6), n(7));
        let crop = image::imageops::crop_imm(&img, x, y, w, h).to_image();
        let big =
            image::imageops::resize(&crop, w * s, h * s, image::imageops::FilterType::Nearest);
        big.save(&args[8]).expect("save");
        return;
    }
    println!("{}x{}", img.width(), img.height());
    for a in &args[2..] {
        let (x, y) = a.split_once(',').expect("x,y");
        let (x, y): (u32, u32) = (x.parse().unwrap(), y.parse().unwrap());
        let p = img.get_pixel(x, y);
        println!(
            "{x},{y}: {} {} {}  ({:.3} {:.3} {:.3})",
            p[0],
            p[1],
            p[2],
            p[0] as f64 / 255.0,
            p[1] as f64 / 255.0,
            p[2] as f64 / 255.0
        );
    }
}
