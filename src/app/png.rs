//! A minimal PNG encoder (8-bit RGBA, no filtering) for "export plot as PNG": the zlib stream
//! comes from `miniz_oxide`, the chunk CRC is CRC-32 (ISO 3309 / PNG spec §5.5).

/// CRC-32 (polynomial 0xEDB88320, reflected), as PNG chunks use it.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xffff_ffffu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xedb8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let start = out.len();
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let crc = crc32(&out[start..]);
    out.extend_from_slice(&crc.to_be_bytes());
}

/// Encodes `width × height` RGBA pixels (row-major, 4 bytes each).
pub fn encode_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    let row = width as usize * 4;
    if rgba.len() != row * height as usize || width == 0 || height == 0 {
        return Err(format!(
            "png: {} bytes for {width}×{height} RGBA",
            rgba.len()
        ));
    }
    let mut raw = Vec::with_capacity((row + 1) * height as usize);
    for r in rgba.chunks(row) {
        raw.push(0); // filter type 0 (none)
        raw.extend_from_slice(r);
    }
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&width.to_be_bytes());
    ihdr.extend_from_slice(&height.to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]); // 8 bit, RGBA, deflate, adaptive, no interlace
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(
        &mut out,
        b"IDAT",
        &miniz_oxide::deflate::compress_to_vec_zlib(&raw, 6),
    );
    chunk(&mut out, b"IEND", &[]);
    Ok(out)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn crc_matches_the_standard_check_value_and_the_iend_chunk() {
        // "123456789" → 0xCBF43926 (the CRC-32 check value); every PNG ends with the IEND CRC
        // AE 42 60 82.
        assert_eq!(crc32(b"123456789"), 0xcbf4_3926);
        assert_eq!(crc32(b"IEND"), 0xae42_6082);
    }

    #[test]
    fn encoded_image_inflates_back_to_the_pixels() {
        let (w, h) = (3u32, 2u32);
        let px: Vec<u8> = (0..(w * h * 4) as u8).collect();
        let png = encode_rgba(w, h, &px).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        // IDAT starts after the signature (8) and IHDR (4 + 4 + 13 + 4).
        let at = 8 + 25;
        let len = u32::from_be_bytes(png[at..at + 4].try_into().unwrap()) as usize;
        assert_eq!(&png[at + 4..at + 8], b"IDAT");
        let raw = miniz_oxide::inflate::decompress_to_vec_zlib(&png[at + 8..at + 8 + len]).unwrap();
        assert_eq!(raw.len(), (1 + 12) * 2);
        assert_eq!(&raw[1..13], &px[..12]);
        assert_eq!(&raw[14..], &px[12..]);
        assert!(encode_rgba(2, 2, &px).is_err());
    }
}
