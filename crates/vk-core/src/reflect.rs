//! Reading block layouts back out of SPIR-V: the member names and byte offsets the
//! compiler gave a uniform or push-constant block, so that a test can hold the Rust side
//! (`#[repr(C)]` structs) to what the shaders really read. Pure code over the words of the
//! module (SPIR-V specification, section 2.3 "Physical Layout"); no Vulkan.

use std::collections::HashMap;

/// `OpName`.
const OP_NAME: u32 = 5;
/// `OpMemberName`.
const OP_MEMBER_NAME: u32 = 6;
/// `OpMemberDecorate`.
const OP_MEMBER_DECORATE: u32 = 72;
/// `Offset` decoration.
const DECORATION_OFFSET: u32 = 35;
/// SPIR-V's magic number.
const MAGIC: u32 = 0x0723_0203;

/// One member of a block: its name and byte offset.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Member {
    /// The member's name in the shader source.
    pub name: String,
    /// `Offset` decoration, in bytes.
    pub offset: u32,
}

/// The members of the struct type named `block` (the block name, e.g. `Frame`), in
/// declaration order. Needs the module's debug names (`-g`); `None` if the name is absent
/// or the bytes are not SPIR-V.
pub fn block_members(spirv: &[u8], block: &str) -> Option<Vec<Member>> {
    if !spirv.len().is_multiple_of(4) || spirv.len() < 20 {
        return None;
    }
    let words: Vec<u32> = spirv
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    if words[0] != MAGIC {
        return None;
    }
    let mut struct_id = None;
    let mut names: HashMap<(u32, u32), String> = HashMap::new();
    let mut offsets: HashMap<(u32, u32), u32> = HashMap::new();
    let mut i = 5; // after the header
    while i < words.len() {
        let count = (words[i] >> 16) as usize;
        let op = words[i] & 0xffff;
        if count == 0 || i + count > words.len() {
            return None;
        }
        let args = &words[i + 1..i + count];
        match op {
            OP_NAME if args.len() >= 2 && string(&args[1..]) == block => struct_id = Some(args[0]),
            OP_MEMBER_NAME if args.len() >= 3 => {
                names.insert((args[0], args[1]), string(&args[2..]));
            }
            OP_MEMBER_DECORATE if args.len() >= 4 && args[2] == DECORATION_OFFSET => {
                offsets.insert((args[0], args[1]), args[3]);
            }
            _ => {}
        }
        i += count;
    }
    let id = struct_id?;
    let mut members: Vec<(u32, Member)> = names
        .iter()
        .filter(|((s, _), _)| *s == id)
        .map(|(&(_, m), name)| {
            (
                m,
                Member {
                    name: name.clone(),
                    offset: *offsets.get(&(id, m)).unwrap_or(&u32::MAX),
                },
            )
        })
        .collect();
    members.sort_by_key(|(m, _)| *m);
    Some(members.into_iter().map(|(_, m)| m).collect())
}

/// A nul-terminated UTF-8 literal packed into words.
fn string(words: &[u32]) -> String {
    let bytes: Vec<u8> = words
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .take_while(|&b| b != 0)
        .collect();
    String::from_utf8_lossy(&bytes).into_owned()
}
