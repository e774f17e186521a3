// Generates the C++ side of the bridge (target/cxxbridge/dem-bridge/src/lib.rs.h)
// under C++11, the standard OpenFOAM v1912 is compiled with.
fn main() {
    cxx_build::bridge("src/lib.rs")
        .include("include")
        .std("c++11")
        .compile("dem-bridge-cxx");
    println!("cargo:rerun-if-changed=src/lib.rs");
    println!("cargo:rerun-if-changed=include/demTransport.H");
}
