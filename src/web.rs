//! Web start and the test hook (wasm32, feature `app`).

use crate::app::hook::AppStateReport;
use eframe::egui_wgpu::{self, wgpu};
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// A file handed over by the page: its name and its bytes, or why they could not be read.
type OpenedFile = (String, Result<Vec<u8>, String>);

thread_local! {
    /// The last published state, serialised only when the page asks for it.
    static STATE: RefCell<Option<AppStateReport>> = const { RefCell::new(None) };
    /// The state last written to `<pre id="app-state">` (frame counter zeroed).
    static DOM_STATE: RefCell<Option<AppStateReport>> = const { RefCell::new(None) };
    static OPENED: RefCell<Vec<OpenedFile>> = const { RefCell::new(Vec::new()) };
    /// The app's egui context, to wake it when a file arrives.
    static CONTEXT: RefCell<Option<eframe::egui::Context>> = const { RefCell::new(None) };
}

/// Called by the page (index.html) with the bytes of each file chosen in `#open-file`.
#[wasm_bindgen]
pub fn open_file_bytes(name: String, bytes: Vec<u8>) {
    queue_opened_file(name, Ok(bytes));
}

/// Queues a file read by the page or the drop handler (or why it could not be read) for the
/// app, and wakes the app: egui paints only on input, and a file that arrives between events
/// would otherwise wait in the queue until the user next moves the mouse.
pub(crate) fn queue_opened_file(name: String, read: Result<Vec<u8>, String>) {
    OPENED.with(|o| o.borrow_mut().push((name, read)));
    CONTEXT.with(|c| {
        if let Some(ctx) = c.borrow().as_ref() {
            ctx.request_repaint();
        }
    });
}

/// Files handed over by [`queue_opened_file`] since the last call.
pub(crate) fn take_opened_files() -> Vec<OpenedFile> {
    OPENED.with(|o| std::mem::take(&mut *o.borrow_mut()))
}

/// Clicks the page's hidden file input (within the user's click, so the browser allows it).
pub(crate) fn click_open_input() -> Result<(), String> {
    let el = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("open-file"))
        .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok())
        .ok_or("open: the page has no <input id=\"open-file\">")?;
    el.click();
    Ok(())
}

/// Offers `bytes` as a download named `name`.
pub(crate) fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let err = |what: &str| format!("download {name}: {what}");
    let array = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let bag = web_sys::BlobPropertyBag::new();
    bag.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&array, &bag)
        .map_err(|_| err("cannot create the blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| err("no object URL"))?;
    let anchor = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.create_element("a").ok())
        .and_then(|e| e.dyn_into::<web_sys::HtmlAnchorElement>().ok())
        .ok_or_else(|| err("no document"))?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// The app's latest state as JSON (`{"ready": false}` before the first frame), serialised on
/// demand (the report inside is pre-serialised text, [`crate::app::hook::ReportJson`]).
#[wasm_bindgen]
pub fn app_state_json() -> String {
    STATE.with(|s| {
        s.borrow()
            .as_ref()
            .and_then(|r| serde_json::to_string(r).ok())
            .unwrap_or_else(|| r#"{"ready":false}"#.to_owned())
    })
}

/// Stores the report for [`app_state_json`] and mirrors it into `<pre id="app-state">` when it
/// changed (the frame counter is left out of the DOM copy so the DOM is not written every frame;
/// the comparison is cheap: the report's JSON is shared, compared by pointer first).
pub(crate) fn publish_state(report: &AppStateReport) {
    STATE.with(|s| *s.borrow_mut() = Some(report.clone()));
    let mut dom = report.clone();
    dom.frame = 0;
    let unchanged = DOM_STATE.with(|d| d.borrow().as_ref() == Some(&dom));
    if unchanged {
        return;
    }
    let Ok(dom_json) = serde_json::to_string(&dom) else {
        return;
    };
    if let Some(el) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("app-state"))
    {
        el.set_text_content(Some(&dom_json));
    }
    DOM_STATE.with(|d| *d.borrow_mut() = Some(dom));
}

/// `?backend=webgl` forces WebGL2; otherwise eframe tries WebGPU first, then WebGL2.
fn wgpu_setup_from_url() -> Option<egui_wgpu::WgpuSetup> {
    let search = web_sys::window()?.location().search().ok()?;
    let params = web_sys::UrlSearchParams::new_with_str(&search).ok()?;
    let backends = match params.get("backend")?.as_str() {
        "webgl" | "webgl2" | "gl" => wgpu::Backends::GL,
        "webgpu" => wgpu::Backends::BROWSER_WEBGPU,
        _ => return None,
    };
    let mut create = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    create.instance_descriptor.backends = backends;
    Some(egui_wgpu::WgpuSetup::CreateNew(create))
}

fn show_fatal(message: &str) {
    if let Some(el) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("fatal"))
    {
        el.set_text_content(Some(message));
        let _ = el.set_attribute("style", "display:block");
    }
}

/// Starts the app on the canvas `#the_canvas_id`.
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show_fatal(&format!(
            "uam-comfort stopped on an internal error. Your scenario is autosaved: reload the page to \
             continue. Details: {info}"
        ));
    }));
    let mut web_options = eframe::WebOptions::default();
    if let Some(setup) = wgpu_setup_from_url() {
        web_options.wgpu_options.wgpu_setup = setup;
    }
    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("the_canvas_id"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_fatal("uam-comfort: no <canvas id=\"the_canvas_id\"> on the page");
            return;
        };
        let result = eframe::WebRunner::new()
            .start(
                canvas,
                web_options,
                Box::new(|cc| {
                    CONTEXT.with(|c| *c.borrow_mut() = Some(cc.egui_ctx.clone()));
                    Ok(Box::new(crate::app::UamComfortApp::new(cc)))
                }),
            )
            .await;
        if let Err(e) = result {
            show_fatal(&format!("uam-comfort failed to start: {e:?}"));
            web_sys::console::error_1(&e);
        }
    });
}
