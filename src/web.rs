//! Web start and the test hook (wasm32, feature `app`).
