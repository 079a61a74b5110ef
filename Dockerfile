# edlopt job service: `docker build -t edlopt . && docker run -p 8080:8080 -v edlopt-data:/data edlopt`

FROM rust:1.95-slim AS build
WORKDIR /src
# Bundled SQLite is compiled from source by libsqlite3-sys (needs only a C compiler, which the image has).
COPY Cargo.toml Cargo.lock build.rs ./
COPY migrations ./migrations
COPY openapi.yaml ./
COPY src ./src
COPY benches ./benches
COPY examples ./examples
RUN cargo build --release --locked --bin edlopt \
 && strip target/release/edlopt \
 && cp target/release/edlopt /usr/local/bin/edlopt

FROM debian:bookworm-slim
RUN apt-get update \
 && apt-get install -y --no-install-recommends ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && groupadd --system --gid 10001 edlopt \
 && useradd --system --uid 10001 --gid edlopt --home-dir /data --shell /usr/sbin/nologin edlopt \
 && mkdir -p /data && chown edlopt:edlopt /data
COPY --from=build /usr/local/bin/edlopt /usr/local/bin/edlopt
COPY examples /usr/share/edlopt/examples
ENV EDLOPT_DATABASE=/data/edlopt.db \
    RUST_LOG=info
VOLUME /data
WORKDIR /data
USER edlopt
EXPOSE 8080
STOPSIGNAL SIGTERM
ENTRYPOINT ["edlopt"]
CMD ["serve", "--bind", "0.0.0.0:8080"]
