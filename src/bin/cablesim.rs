fn main() {
    eprintln!("cablesim: not built yet");
    std::process::exit(2)
}
