use std::process::ExitCode;

fn main() -> ExitCode {
    quatlesson::cli::main()
}
