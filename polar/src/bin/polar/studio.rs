//! `polar studio`: the design studio, one page on this machine (polar-studio).

use std::net::IpAddr;

use crate::Failure;

/// Where the studio listens.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// The first port to try; the next free one is taken when it is busy.
    #[arg(long, default_value_t = polar_studio::DEFAULT_PORT)]
    port: u16,
    /// Open the page in the default browser once the server listens.
    #[arg(long)]
    open: bool,
    /// The address to bind. Loopback (127.0.0.1) unless given: any other address makes
    /// the studio, which compiles and runs what it is sent, reachable from the network.
    #[arg(long)]
    host: Option<IpAddr>,
}

pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let runtime = tokio::runtime::Runtime::new()
        .map_err(|e| Failure::Input(format!("cannot start the server: {e}")))?;
    runtime.block_on(async {
        let host = args.host.unwrap_or(polar_studio::LOOPBACK);
        let listener = polar_studio::bind(host, args.port)
            .await
            .map_err(|e| Failure::Input(format!("cannot listen on {host}: {e}")))?;
        let address = listener
            .local_addr()
            .map_err(|e| Failure::Input(e.to_string()))?;
        let url = format!("http://{address}/");
        println!("polar studio at {url}");
        if !host.is_loopback() {
            eprintln!("warning: listening on {host}, beyond this machine");
        }
        if args.open {
            open(&url);
        }
        polar_studio::serve(listener)
            .await
            .map_err(|e| Failure::Input(format!("the server stopped: {e}")))
    })
}

/// Opens `url` in the desktop's browser, if there is one to ask.
fn open(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    if let Err(error) = std::process::Command::new(opener).arg(url).spawn() {
        eprintln!("cannot open a browser ({opener}: {error}); open {url} yourself");
    }
}
