//! The `gimbal` binary: the desktop app, and command-line tools.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use gimbal_app::cli::{Command, USAGE, parse};
    use std::process::ExitCode;

    let args: Vec<String> = std::env::args().skip(1).collect();
    match parse(&args) {
        Ok(Command::App) => run_app(gimbal_app::AppOptions::default()),
        Ok(Command::Open(link)) => run_app(gimbal_app::AppOptions {
            link: Some(link),
            ..Default::default()
        }),
        Ok(Command::Screenshot(path)) => run_app(gimbal_app::AppOptions {
            screenshot_to: Some(path),
            ..Default::default()
        }),
        Ok(Command::Help) => {
            print!("{USAGE}");
            ExitCode::SUCCESS
        }
        Ok(Command::Version) => {
            println!("gimbal {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        Ok(Command::Convert(args)) => {
            let stdin = std::io::stdin();
            let result =
                gimbal_app::cli::convert::run(&args, &mut stdin.lock(), &mut std::io::stdout());
            json_exit(result.map(|()| None))
        }
        Ok(Command::Interpolate(args)) => {
            json_exit(gimbal_app::cli::interpolate::run(&args).map(Some))
        }
        Ok(Command::Affine(args)) => json_exit(gimbal_app::cli::affine::run(&args).map(Some)),
        Err(err) => {
            eprintln!("gimbal: {err}");
            ExitCode::from(2)
        }
    }
}

/// Prints a subcommand's JSON (if it has not printed its own), or its error
/// on stderr with exit code 2 and nothing on stdout.
#[cfg(not(target_arch = "wasm32"))]
fn json_exit(result: Result<Option<serde_json::Value>, String>) -> std::process::ExitCode {
    match result {
        Ok(value) => {
            if let Some(value) = value {
                println!("{value}");
            }
            std::process::ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("gimbal: {message}");
            std::process::ExitCode::from(2)
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn run_app(app_options: gimbal_app::AppOptions) -> std::process::ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: egui::ViewportBuilder::default()
            .with_title("Gimbal")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([480.0, 320.0]),
        ..Default::default()
    };
    let result = eframe::run_native(
        "Gimbal",
        options,
        Box::new(|cc| Ok(Box::new(gimbal_app::GimbalApp::new(cc, app_options)))),
    );
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("gimbal: could not open the window: {err}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// On the web the entry point is `gimbal_app::web::start`, called by the page.
#[cfg(target_arch = "wasm32")]
fn main() {}
