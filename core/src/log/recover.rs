//! Recovery of a log whose writer died (SIGKILL, power loss): read it linearly up to the first
//! record that cannot be parsed (a chunk cut short) and write what was read to a new, indexed
//! MCAP file.

use super::LogError;
use mcap::read::{ChunkFlattener, Options};
use mcap::records::{MessageHeader, Record};
use std::collections::HashMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

/// What a recovery pass found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RecoverReport {
    /// Messages copied.
    pub messages: u64,
    /// Metadata records copied.
    pub metadata: u64,
    /// Attachments copied.
    pub attachments: u64,
    /// True when the input ended in a record that could not be read (a cut-off chunk or a
    /// missing footer); false for a complete file.
    pub truncated: bool,
}

/// Copies every readable record of `input` into a new indexed MCAP file `output`.
pub fn recover(input: &Path, output: &Path) -> Result<RecoverReport, LogError> {
    let io_err = |path: &Path| {
        let path = path.to_path_buf();
        move |source| LogError::Io {
            path: path.clone(),
            source,
        }
    };
    let bytes = std::fs::read(input).map_err(io_err(input))?;
    let out = File::create(output).map_err(io_err(output))?;
    let mcap_err = |e| LogError::from_mcap(output, e);
    let mut w = super::write_options(super::LogCompression::Lz4)
        .create(BufWriter::new(out))
        .map_err(mcap_err)?;
    let mut report = RecoverReport::default();
    let mut schemas: HashMap<u16, u16> = HashMap::new();
    let mut channels: HashMap<u16, u16> = HashMap::new();
    let records = ChunkFlattener::new_with_options(&bytes, Options::IgnoreEndMagic.into())
        .map_err(|e| LogError::from_mcap(input, e))?;
    let mut complete = false;
    for record in records {
        let Ok(record) = record else {
            report.truncated = true;
            break;
        };
        match record {
            Record::Schema { header, data } => {
                let id = w
                    .add_schema(&header.name, &header.encoding, &data)
                    .map_err(mcap_err)?;
                schemas.insert(header.id, id);
            }
            Record::Channel(c) => {
                let schema = schemas.get(&c.schema_id).copied().unwrap_or(0);
                let id = w
                    .add_channel(schema, &c.topic, &c.message_encoding, &c.metadata)
                    .map_err(mcap_err)?;
                channels.insert(c.id, id);
            }
            Record::Message { header, data } => {
                if let Some(&channel_id) = channels.get(&header.channel_id) {
                    w.write_to_known_channel(
                        &MessageHeader {
                            channel_id,
                            ..header
                        },
                        &data,
                    )
                    .map_err(mcap_err)?;
                    report.messages += 1;
                }
            }
            Record::Metadata(m) => {
                w.write_metadata(&m).map_err(mcap_err)?;
                report.metadata += 1;
            }
            Record::Attachment { header, data, .. } => {
                w.attach(&mcap::Attachment {
                    log_time: header.log_time,
                    create_time: header.create_time,
                    name: header.name,
                    media_type: header.media_type,
                    data,
                })
                .map_err(mcap_err)?;
                report.attachments += 1;
            }
            Record::DataEnd(_) | Record::Footer(_) => complete = true,
            _ => {}
        }
        if complete {
            break;
        }
    }
    report.truncated |= !complete;
    w.finish().map_err(mcap_err)?;
    Ok(report)
}
