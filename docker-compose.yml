# The planning server and the ingest worker on one shared database volume.
#
#   printf 'robot = ["%s"]\nfleet = ["%s"]\noperator = ["%s"]\n' \
#     "$(openssl rand -hex 24)" "$(openssl rand -hex 24)" "$(openssl rand -hex 24)" > tokens.toml
#   docker compose up --build
#
# Bearer tokens are required because the server binds all interfaces inside the container
# (without tokens it refuses anything but loopback). Tests never need Docker.
services:
  server:
    build: .
    image: aad-planner
    command:
      - --http-addr=0.0.0.0:8080
      - --grpc-addr=0.0.0.0:50051
      - --tokens-file=/run/secrets/aad_tokens
    environment:
      AAD_SEED_ENTRIES: "200"
    ports:
      - "127.0.0.1:8080:8080"
      - "127.0.0.1:50051:50051"
    volumes:
      - data:/data
    secrets:
      - aad_tokens
    stop_signal: SIGTERM
    stop_grace_period: 30s
    restart: unless-stopped

  worker:
    image: aad-planner
    depends_on:
      - server
    entrypoint: ["aad-ingest"]
    command: ["worker", "--db", "/data/aad.sqlite", "--name", "compose-worker"]
    volumes:
      - data:/data
    restart: unless-stopped

volumes:
  data:

secrets:
  aad_tokens:
    file: ./tokens.toml
