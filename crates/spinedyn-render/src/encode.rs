//! Indexed frames to PNG and GIF bytes (written to disk by [`crate::animate::write_bytes`]).

use crate::error::Result;
use crate::palette::Palette;
use crate::raster::Framebuffer;

/// PNG bytes of one frame: an 8-bit indexed image with the palette as PLTE (PNG spec,
/// colour type 3).
pub fn png_bytes(frame: &Framebuffer, palette: &Palette) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, frame.width(), frame.height());
        enc.set_color(png::ColorType::Indexed);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_palette(palette.rgb());
        let mut w = enc.write_header()?;
        w.write_image_data(frame.pixels())?;
        w.finish()?;
    }
    Ok(out)
}

/// An animated GIF being assembled in memory: one global colour table (the palette),
/// looping forever, `delay_cs` hundredths of a second per frame (GIF89a's unit).
pub struct GifWriter {
    encoder: gif::Encoder<Vec<u8>>,
    delay_cs: u16,
}

impl GifWriter {
    /// A GIF of `width` x `height` frames over `palette`.
    pub fn new(width: u32, height: u32, palette: &Palette, delay_cs: u16) -> Result<GifWriter> {
        let (w, h) = (side(width), side(height));
        let mut encoder = gif::Encoder::new(Vec::new(), w, h, &palette.rgb())?;
        encoder.set_repeat(gif::Repeat::Infinite)?;
        Ok(GifWriter { encoder, delay_cs })
    }

    /// Appends a frame.
    pub fn push(&mut self, frame: &Framebuffer) -> Result<()> {
        let mut f = gif::Frame::from_indexed_pixels(
            side(frame.width()),
            side(frame.height()),
            frame.pixels(),
            None,
        );
        f.delay = self.delay_cs;
        Ok(self.encoder.write_frame(&f)?)
    }

    /// The finished GIF bytes.
    pub fn finish(self) -> Result<Vec<u8>> {
        Ok(self
            .encoder
            .into_inner()
            .map_err(gif::EncodingError::from)?)
    }
}

/// A side length for GIF's 16-bit fields (sizes are checked against
/// [`crate::MAX_SIDE_PX`] < 65536 before any frame is made).
fn side(px: u32) -> u16 {
    u16::try_from(px).unwrap_or(u16::MAX)
}
