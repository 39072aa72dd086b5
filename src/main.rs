fn main() {
    eprintln!("railbridge: the CLI is not built yet");
    std::process::exit(2);
}
