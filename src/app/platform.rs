//! What differs between the browser and a native window: clock, storage, the URL fragment, file
//! download and upload. Natively, storage and links are no-ops, "save" writes to the working
//! directory and files are opened by drag and drop.

/// Milliseconds from an arbitrary origin (performance.now() on the web).
pub fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or(0.0, |p| p.now())
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        static T0: OnceLock<std::time::Instant> = OnceLock::new();
        T0.get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
            * 1e3
    }
}

/// Key of the autosaved scenario in the browser's local storage.
pub const AUTOSAVE_KEY: &str = "uam-comfort/autosave/v1";

/// Reads a value from local storage (web) or nothing (native).
pub fn storage_get(key: &str) -> Option<String> {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()?
            .local_storage()
            .ok()??
            .get_item(key)
            .ok()?
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = key;
        None
    }
}

/// Writes a value to local storage (web); returns whether it was stored.
pub fn storage_set(key: &str, value: &str) -> bool {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.local_storage().ok().flatten())
            .is_some_and(|s| s.set_item(key, value).is_ok())
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = (key, value);
        false
    }
}

/// A query parameter of the page URL (`?preset=multicopter.json`), web only.
pub fn query_param(name: &str) -> Option<String> {
    #[cfg(target_arch = "wasm32")]
    {
        let search = web_sys::window()?.location().search().ok()?;
        web_sys::UrlSearchParams::new_with_str(&search)
            .ok()?
            .get(name)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = name;
        None
    }
}

/// The page's URL fragment (with `#`), web only.
pub fn location_hash() -> Option<String> {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()?.location().hash().ok()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        None
    }
}

/// The page URL with `fragment` (without `#`), set in the address bar without reloading; returns
/// the full link. Native: the fragment alone.
pub fn set_location_hash(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        if let Some(w) = web_sys::window() {
            let loc = w.location();
            let _ = loc.set_hash(fragment);
            if let Ok(href) = loc.href() {
                return href;
            }
        }
        format!("#{fragment}")
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        format!("#{fragment}")
    }
}

/// Offers `text` as a file download (web) or writes it to `name` in the working directory
/// (native). Returns a message for the status line.
pub fn save_text(name: &str, mime: &str, text: &str) -> Result<String, String> {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::download(name, mime, text.as_bytes())?;
        Ok(format!("downloaded {name}"))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        std::fs::write(name, text).map_err(|e| format!("{name}: {e}"))?;
        Ok(format!("wrote {name}"))
    }
}

/// Offers bytes (e.g. a PNG) as a file download (web) or writes them (native).
pub fn save_bytes(name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::download(name, mime, bytes)?;
        Ok(format!("downloaded {name}"))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        std::fs::write(name, bytes).map_err(|e| format!("{name}: {e}"))?;
        Ok(format!("wrote {name}"))
    }
}

/// Opens the browser's file picker (the page's hidden `<input type=file id=open-file>`); the
/// chosen file arrives through [`take_opened_files`]. Native: drag and drop a file instead.
pub fn request_open_file() -> Result<(), String> {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::click_open_input()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        Err("open: drag and drop a .json scenario or a .csv record onto the window".to_owned())
    }
}

/// Files chosen in the picker or dropped (web) since the last call: (name, bytes or why they
/// could not be read).
pub fn take_opened_files() -> Vec<(String, Result<Vec<u8>, String>)> {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::take_opened_files()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        Vec::new()
    }
}
