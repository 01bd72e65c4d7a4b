# The planning server, the ingest worker and the thin client in one image.
#   docker build -t aad-planner .
#   docker compose up        (see docker-compose.yml and the README)
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked -p server -p ingest -p client \
 && mkdir -p /out && cp target/release/aad-server target/release/aad-ingest target/release/aad-client /out/

FROM debian:bookworm-slim
RUN useradd --system --create-home --home-dir /var/lib/aad aad \
 && mkdir /data && chown aad /data
COPY --from=build /out/ /usr/local/bin/
COPY assets/ /opt/aad/assets/
ENV AAD_ASSETS_DIR=/opt/aad/assets \
    AAD_DATA_DIR=/data \
    AAD_DB=/data/aad.sqlite
VOLUME ["/data"]
USER aad
EXPOSE 8080 50051
ENTRYPOINT ["aad-server"]
