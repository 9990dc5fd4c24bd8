//! `cargo run -p opengl`: a canonical scene drawn by OpenGL from the
//! lecture's GLSL, with the flags of every comparison binary; `--against-cpu`
//! also draws each panel by the CPU pipeline and says where they differ.

use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    command::remove_unfinished_on_signal();
    let offer = scenes::Comparison::offer(&opengl::COMPARISON);
    let mut args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    let against = args.iter().any(|a| a == "--against-cpu");
    args.retain(|a| a != "--against-cpu");
    let request = match command::parse(&offer, &args) {
        Ok(r) => r,
        Err(command::CliError::Help(text)) => {
            println!(
                "{text}  --against-cpu  also draw each panel by the CPU pipeline and say where they differ"
            );
            return ExitCode::SUCCESS;
        }
        Err(command::CliError::Invalid(line)) => {
            eprintln!("{line}");
            return ExitCode::from(2);
        }
    };
    if request.inspect.is_some() {
        return command::fail(
            offer.binary,
            "--inspect: the GL binary has no pixel inspector (cargo run -p pipeline -- --inspect X,Y has)",
        );
    }
    let renderer = match opengl::draw::renderer() {
        Ok(r) => r,
        Err(e) => return command::fail(offer.binary, e),
    };
    if against && let Err(e) = against_cpu(&request) {
        return command::fail(offer.binary, e);
    }
    let status = command::write(
        &offer,
        &request,
        command::draw(&opengl::COMPARISON, &request),
    );
    // After the path (standard output holds only what was written, as for
    // every comparison binary): who drew it.
    if status == ExitCode::SUCCESS {
        eprintln!("drawn by {renderer}");
    }
    status
}

/// Each panel drawn by GL and by the scene's CPU comparison: the counts
/// printed, and where they differ written beside `--out`.
fn against_cpu(request: &command::Request) -> Result<(), String> {
    use scenes::Interpolation;
    let view = &request.view;
    let cpu = opengl::cpu(view.scene.name());
    let background = match view.shade {
        scenes::Shade::Uv => canvas::UV_BACKGROUND,
        _ => canvas::BACKGROUND.map(u16::from),
    };
    let mut maps = Vec::new();
    for (name, mode) in ["affine", "correct"].into_iter().zip(Interpolation::BOTH) {
        let gl = scenes::Comparison::panel(&opengl::COMPARISON, view, mode)
            .map_err(|e| e.to_string())?;
        let theirs = cpu.panel(view, mode).map_err(|e| e.to_string())?;
        let (a, map) = opengl::against::apart(&gl, &theirs, background)
            .ok_or("the CPU panel has another size or depth")?;
        let _ = writeln!(
            std::io::stderr(),
            "{name}: {} of {} pixels differ from the CPU pipeline's ({} in coverage), by at most {} codes",
            a.differ,
            a.pixels,
            a.coverage,
            a.most
        );
        maps.push(map);
    }
    let out = request.prepare_out()?;
    let stem = out
        .file_stem()
        .map_or("opengl".into(), |s| s.to_string_lossy().into_owned());
    let path = out.with_file_name(format!("{stem}-against-cpu.png"));
    let picture = canvas::Picture::Rgb8(canvas::figure(
        "where OpenGL and the CPU pipeline differ: white equal, black coverage, red the colour",
        &[("noperspective", &maps[0]), ("smooth", &maps[1])],
    ));
    picture.save(&path).map_err(|e| e.to_string())?;
    let _ = writeln!(std::io::stderr(), "where they differ: {}", path.display());
    Ok(())
}
