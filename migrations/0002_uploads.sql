-- Uploads of finished Action Data by fleet clients: an idempotency key maps to the first
-- upload's result, so a retried upload (same key) stores nothing and gets the same answer.
CREATE TABLE uploads (
    idempotency_key TEXT    PRIMARY KEY,
    submitted_by    TEXT    NOT NULL,
    -- The entry ids of the first upload, in order, as a JSON array; and which were duplicates.
    ids             TEXT    NOT NULL,
    duplicates      TEXT    NOT NULL,
    created_at_ms   INTEGER NOT NULL
) WITHOUT ROWID;
