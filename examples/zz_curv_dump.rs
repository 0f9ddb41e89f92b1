fn main() {
    let path = std::env::args().nth(1).unwrap();
    let m = mesh::Mesh::load(&path).unwrap();
    let c = mesh::curvature::compute(&m.vertices, &m.indices);
    eprintln!("fs {}", c.feature_size);
    for (v, k) in m.vertices.iter().zip(&c.vertices) {
        println!(
            "{} {} {} {} {} {} {} {} {}",
            v.position[0],
            v.position[1],
            v.position[2],
            k.k1,
            k.k2,
            k.dcurv[0],
            k.dcurv[1],
            k.dcurv[2],
            k.dcurv[3]
        );
    }
}
