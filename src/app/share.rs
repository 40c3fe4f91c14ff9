//! Share links: the scenario JSON, DEFLATE-compressed (RFC 1951, `miniz_oxide`) and base64url
//! encoded without padding (RFC 4648 §5), in the URL fragment `#s=…` (never sent to a server).

/// Fragment key of a shared scenario.
pub const FRAGMENT_KEY: &str = "s=";
/// Largest decompressed scenario accepted from a link, bytes (a guard against deflate bombs).
pub const MAX_SCENARIO_BYTES: usize = 8 << 20;

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// base64url without padding.
pub fn base64url_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..=chunk.len() {
            out.push(char::from(ALPHABET[((n >> (18 - 6 * i)) & 63) as usize]));
        }
    }
    out
}

/// Decodes base64url (padding optional); the error names the first bad character.
pub fn base64url_decode(text: &str) -> Result<Vec<u8>, String> {
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    let mut acc: u32 = 0;
    let mut bits = 0;
    for (i, c) in text.bytes().enumerate() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'-' | b'+' => 62,
            b'_' | b'/' => 63,
            _ => {
                return Err(format!(
                    "share link: invalid character {:?} at position {i}",
                    char::from(c)
                ));
            }
        };
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push(((acc >> bits) & 0xff) as u8);
        }
    }
    if bits >= 6 {
        return Err("share link: truncated (a lone trailing character)".to_owned());
    }
    Ok(out)
}

/// The fragment (without `#`) that carries `json`.
pub fn encode_fragment(json: &str) -> String {
    let compressed = miniz_oxide::deflate::compress_to_vec(json.as_bytes(), 9);
    format!("{FRAGMENT_KEY}{}", base64url_encode(&compressed))
}

/// The scenario JSON carried by a fragment (with or without `#`); `Ok(None)` if the fragment
/// carries none.
pub fn decode_fragment(fragment: &str) -> Result<Option<String>, String> {
    let fragment = fragment.trim_start_matches('#');
    let Some(payload) = fragment.strip_prefix(FRAGMENT_KEY) else {
        return Ok(None);
    };
    let compressed = base64url_decode(payload)?;
    let bytes = miniz_oxide::inflate::decompress_to_vec_with_limit(&compressed, MAX_SCENARIO_BYTES)
        .map_err(|e| format!("share link: not a compressed scenario ({:?})", e.status))?;
    String::from_utf8(bytes)
        .map(Some)
        .map_err(|_| "share link: the scenario is not UTF-8 text".to_owned())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn rfc4648_test_vectors() {
        // RFC 4648 §10 (base64, whose padding-free url variant differs only in '+', '/').
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg"),
            ("fo", "Zm8"),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg"),
            ("fooba", "Zm9vYmE"),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64url_encode(plain.as_bytes()), coded);
            assert_eq!(base64url_decode(coded).unwrap(), plain.as_bytes());
            assert_eq!(
                base64url_decode(&format!("{coded}==")).unwrap(),
                plain.as_bytes()
            );
        }
        assert_eq!(base64url_encode(&[0xfb, 0xff]), "-_8");
    }

    #[test]
    fn scenario_round_trips_and_broken_links_are_refused() {
        let json = crate::app::session::PRESETS[0].1;
        let fragment = encode_fragment(json);
        assert!(
            fragment.len() < json.len() / 3,
            "compressed: {}",
            fragment.len()
        );
        assert_eq!(
            decode_fragment(&format!("#{fragment}")).unwrap().unwrap(),
            json
        );
        assert_eq!(decode_fragment("#other").unwrap(), None);
        assert!(
            decode_fragment("#s=abc*def")
                .unwrap_err()
                .contains("position 3")
        );
        let truncated = &fragment[..fragment.len() / 2];
        assert!(decode_fragment(truncated).is_err());
    }
}
