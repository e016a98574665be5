//! The `gimbal` binary: the desktop app, and command-line tools.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use gimbal_app::cli::{Command, parse};
    use std::process::ExitCode;

    let cli = match parse(std::env::args_os()) {
        Ok(cli) => cli,
        Err(err) => {
            // Help and version go to stdout with code 0; errors to stderr with 2.
            let _ = err.print();
            return ExitCode::from(u8::try_from(err.exit_code()).unwrap_or(2));
        }
    };
    let network = match cli
        .broker
        .as_deref()
        .map(|url| gimbal_app::class::native::NativeNetwork::new(url, cli.students.clone()))
    {
        Some(Err(message)) => return text_exit(Err(message)),
        Some(Ok(network)) => Some(network),
        None => None,
    };
    let run_app = |options| run_app(options, network);
    match cli.command {
        None => run_app(gimbal_app::AppOptions::default()),
        Some(Command::Open { link }) => match gimbal_app::cli::link_or_scene(&link) {
            Ok(link) => run_app(gimbal_app::AppOptions {
                link: Some(link),
                ..Default::default()
            }),
            Err(message) => json_exit(Err(message)),
        },
        Some(Command::Screenshot { file, link }) => run_app(gimbal_app::AppOptions {
            screenshot_to: Some(file),
            link,
            ..Default::default()
        }),
        Some(Command::Convert(args)) => {
            let stdin = std::io::stdin();
            let result =
                gimbal_app::cli::convert::run(&args, &mut stdin.lock(), &mut std::io::stdout());
            json_exit(result.map(|()| None))
        }
        Some(Command::Interpolate(args)) => {
            json_exit(gimbal_app::cli::interpolate::run(&args).map(Some))
        }
        Some(Command::Affine(args)) => json_exit(gimbal_app::cli::affine::run(&args).map(Some)),
        Some(Command::Render(args)) => json_exit(gimbal_app::cli::render::run(&args).map(Some)),
        Some(Command::Posters(args)) => match gimbal_app::cli::posters::run(&args) {
            Ok(outcome) => {
                for problem in &outcome.problems {
                    eprintln!("gimbal posters: {problem}");
                }
                println!("{}", outcome.summary);
                // The good boxes have their posters; a bad one fails a build.
                if outcome.problems.is_empty() {
                    std::process::ExitCode::SUCCESS
                } else {
                    std::process::ExitCode::FAILURE
                }
            }
            Err(message) => json_exit(Err(message)),
        },
        Some(Command::Exercise { command }) => text_exit(gimbal_app::cli::exercise::run(&command)),
        Some(Command::Grade(args)) => match gimbal_app::cli::grade::run(&args) {
            Ok((out, bad)) => {
                for row in bad {
                    eprintln!("gimbal grade: skipped {row}");
                }
                text_exit(Ok(out))
            }
            Err(message) => text_exit(Err(message)),
        },
        Some(Command::Sheet(args)) => text_exit(gimbal_app::cli::sheet::run(&args)),
        Some(Command::View(args)) => json_exit(gimbal_app::cli::view::run(&args).map(Some)),
        Some(Command::Code(args)) => text_exit(gimbal_app::cli::code::run(&args)),
        Some(Command::Compare(args)) => text_exit(gimbal_app::cli::compare::run(&args)),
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

/// Prints a subcommand's text, or its error on stderr with exit code 2.
#[cfg(not(target_arch = "wasm32"))]
fn text_exit(result: Result<String, String>) -> std::process::ExitCode {
    match result {
        Ok(text) => {
            print!("{text}");
            if !text.ends_with('\n') {
                println!();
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
fn run_app(
    mut app_options: gimbal_app::AppOptions,
    network: Option<gimbal_app::class::native::NativeNetwork>,
) -> std::process::ExitCode {
    // The desktop's languages, best first; the saved state may override.
    let locales: Vec<String> = sys_locale::get_locales().collect();
    app_options.lang = gimbal_app::words::Lang::preferred(locales.iter().map(String::as_str));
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
        Box::new(|cc| {
            let mut app = gimbal_app::GimbalApp::new(cc, app_options);
            if let Some(network) = network {
                app.set_class_network(Box::new(network));
            }
            Ok(Box::new(app))
        }),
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
