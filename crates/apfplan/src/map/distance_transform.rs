//! Exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher, "Distance
//! Transforms of Sampled Functions", 2012): a column pass gives the 1-D distance to the nearest
//! occupied point of each column, a row pass takes the lower envelope of the parabolas
//! (x − q)² + g(q). Linear time. All arithmetic is on integers (squared distances, parabola
//! intersections compared as exact fractions), so the result is exact.

/// The value of a point with no occupied point in the whole grid.
pub const UNREACHED: u32 = u32::MAX;

/// Squared Euclidean distance from every point of a `width × height` grid (row-major) to the
/// nearest point where `occupied(x, y)` holds (0 there); [`UNREACHED`] everywhere when none does.
/// `occupied` is called row by row, each point once. The squared distances must fit a `u32`
/// (width² + height² < 2³²).
pub fn squared_edt(width: usize, height: usize, mut occupied: impl FnMut(usize, usize) -> bool) -> Vec<u32> {
    let n = width * height;
    let mut out = vec![UNREACHED; n];
    if n == 0 {
        return out;
    }
    // Column pass, two row-major sweeps: 1-D distance along y to the nearest occupied point.
    let mut any = false;
    for y in 0..height {
        for x in 0..width {
            let i = y * width + x;
            if occupied(x, y) {
                out[i] = 0;
                any = true;
            } else if y > 0 && out[i - width] != UNREACHED {
                out[i] = out[i - width] + 1;
            }
        }
    }
    if !any {
        return out;
    }
    for y in (0..height.saturating_sub(1)).rev() {
        for x in 0..width {
            let i = y * width + x;
            let below = out[i + width];
            if below != UNREACHED && below + 1 < out[i] {
                out[i] = below + 1;
            }
        }
    }
    // Squares of the 1-D distances (an unreached column stays unreached).
    for v in out.iter_mut() {
        if *v != UNREACHED {
            *v *= *v;
        }
    }
    // Row pass: the lower envelope of the parabolas of each row.
    let mut f = vec![0i64; width];
    let mut v = vec![0usize; width];
    // Intersection abscissa of envelope pieces k-1 and k, as num / den (den > 0).
    let mut z: Vec<(i64, i64)> = vec![(0, 1); width + 1];
    for y in 0..height {
        let row = &mut out[y * width..(y + 1) * width];
        let mut k: isize = -1;
        for q in 0..width {
            if row[q] == UNREACHED {
                f[q] = -1;
                continue;
            }
            f[q] = i64::from(row[q]);
            let qi = q as i64;
            loop {
                if k < 0 {
                    k = 0;
                    v[0] = q;
                    break;
                }
                let p = v[k as usize];
                let pi = p as i64;
                // s = ((f[q] + q²) − (f[p] + p²)) / (2(q − p))
                let num = (f[q] + qi * qi) - (f[p] + pi * pi);
                let den = 2 * (qi - pi);
                // Pop piece k when the new parabola is below it from before its start on.
                if k > 0 {
                    let (zn, zd) = z[k as usize];
                    if i128::from(num) * i128::from(zd) <= i128::from(zn) * i128::from(den) {
                        k -= 1;
                        continue;
                    }
                }
                k += 1;
                v[k as usize] = q;
                z[k as usize] = (num, den);
                break;
            }
        }
        if k < 0 {
            continue; // the row stays unreached (cannot happen when any point is occupied)
        }
        let last = k as usize;
        let mut k = 0usize;
        for (x, cell) in row.iter_mut().enumerate() {
            let xi = x as i64;
            // Advance while the next piece starts at or before x: z[k+1] <= x.
            while k < last && {
                let (zn, zd) = z[k + 1];
                zn <= xi * zd
            } {
                k += 1;
            }
            let dx = xi - v[k] as i64;
            let d = dx * dx + f[v[k]];
            *cell = u32::try_from(d).unwrap_or(UNREACHED - 1);
        }
    }
    out
}

/// The same by brute force, O(n²): for tests.
pub fn squared_edt_brute_force(width: usize, height: usize, occupied: &[bool]) -> Vec<u32> {
    let pts: Vec<(i64, i64)> = (0..width * height).filter(|&i| occupied[i]).map(|i| ((i % width) as i64, (i / width) as i64)).collect();
    (0..width * height)
        .map(|i| {
            let (x, y) = ((i % width) as i64, (i / width) as i64);
            pts.iter().map(|&(px, py)| ((px - x) * (px - x) + (py - y) * (py - y)) as u32).min().unwrap_or(UNREACHED)
        })
        .collect()
}
