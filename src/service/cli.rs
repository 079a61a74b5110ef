//! `edlopt token …` and `edlopt gc`: work on the database directly,
//! migrating it if needed, beside a running server or without one.

use anyhow::{Context, Result, bail};

use crate::store::{DatabaseUrl, Store};
use crate::team::{Role, check_token_name, parse_age};

/// `edlopt token` subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum TokenCommand {
    /// Create a token; prints it (once) on stdout's last line.
    Create {
        #[arg(long, env = "EDLOPT_DATABASE", default_value = "./edlopt.db")]
        database: DatabaseUrl,
        /// The token's name: jobs it submits are owned by this name.
        #[arg(long)]
        name: String,
        #[arg(long, value_enum)]
        role: Role,
    },
    /// List tokens: name, role, created, last used (never the tokens).
    List {
        #[arg(long, env = "EDLOPT_DATABASE", default_value = "./edlopt.db")]
        database: DatabaseUrl,
    },
    /// Revoke a token at once (its dashboard sessions end too).
    Revoke {
        #[arg(long, env = "EDLOPT_DATABASE", default_value = "./edlopt.db")]
        database: DatabaseUrl,
        name: String,
    },
}

/// `edlopt gc` options.
#[derive(Debug, clap::Args)]
pub struct GcArgs {
    #[arg(long, env = "EDLOPT_DATABASE", default_value = "./edlopt.db")]
    pub database: DatabaseUrl,
    /// Purge deleted jobs deleted at least this long ago (e.g. 30d, 12h, 0s).
    #[arg(long)]
    pub deleted_older_than: Option<String>,
    /// Retention: purge finished jobs that finished at least this long ago.
    #[arg(long)]
    pub finished_older_than: Option<String>,
}

fn runtime() -> Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .context("building the tokio runtime")
}

async fn with_store<T>(db: &DatabaseUrl, f: impl AsyncFnOnce(&Store) -> Result<T>) -> Result<T> {
    let (store, writer) = Store::connect(db)
        .await
        .with_context(|| format!("opening database {db}"))?;
    let out = f(&store).await;
    writer.close().await;
    store.close().await;
    out
}

pub fn token(cmd: TokenCommand) -> Result<()> {
    runtime()?.block_on(async {
        match cmd {
            TokenCommand::Create {
                database,
                name,
                role,
            } => {
                if let Err(m) = check_token_name(&name) {
                    bail!("invalid --name {name:?}: {m}");
                }
                with_store(&database, async |s| {
                    match s.create_token(&name, role).await? {
                        Some(token) => {
                            eprintln!(
                                "created {role} token {name:?}; it is shown this once (only its SHA-256 is stored):"
                            );
                            println!("{token}");
                            Ok(())
                        }
                        None => bail!("a token named {name:?} exists (revoke it first)"),
                    }
                })
                .await
            }
            TokenCommand::List { database } => {
                with_store(&database, async |s| {
                    let tokens = s.list_tokens().await?;
                    println!(
                        "{:<24} {:<7} {:<25} LAST USED",
                        "NAME", "ROLE", "CREATED"
                    );
                    for t in tokens {
                        println!(
                            "{:<24} {:<7} {:<25} {}",
                            t.name,
                            t.role.as_str(),
                            t.created_at,
                            t.last_used_at.as_deref().unwrap_or("never")
                        );
                    }
                    Ok(())
                })
                .await
            }
            TokenCommand::Revoke { database, name } => {
                with_store(&database, async |s| {
                    if s.revoke_token(&name).await? {
                        eprintln!("revoked token {name:?}");
                        Ok(())
                    } else {
                        bail!("no token named {name:?}")
                    }
                })
                .await
            }
        }
    })
}

pub fn gc(args: GcArgs) -> Result<()> {
    let age = |flag: &str, v: &Option<String>| {
        v.as_deref()
            .map(parse_age)
            .transpose()
            .map_err(|m| anyhow::anyhow!("invalid {flag}: {m}"))
    };
    let deleted = age("--deleted-older-than", &args.deleted_older_than)?;
    let finished = age("--finished-older-than", &args.finished_older_than)?;
    if deleted.is_none() && finished.is_none() {
        bail!("nothing to do: give --deleted-older-than and/or --finished-older-than");
    }
    runtime()?.block_on(with_store(&args.database, async |s| {
        let r = s.gc(deleted, finished).await?;
        // A deleted study's child jobs count among the deleted jobs.
        println!(
            "purged {} deleted job(s) and {} finished job(s); {} deleted study(ies)",
            r.deleted_jobs_purged, r.finished_jobs_purged, r.deleted_studies_purged
        );
        Ok(())
    }))
}
