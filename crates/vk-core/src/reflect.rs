//! Reading layouts back out of SPIR-V: the member names and byte offsets the compiler
//! gave a uniform or push-constant block, so that a test can hold the Rust side
//! (`#[repr(C)]` structs) to what the shaders really read; and the locations of a stage's
//! inputs, which the model pass's vertex input state is built from. Pure code over the words of the
//! module (SPIR-V specification, section 2.3 "Physical Layout"); no Vulkan.

use std::collections::HashMap;

/// `OpName`.
const OP_NAME: u32 = 5;
/// `OpMemberName`.
const OP_MEMBER_NAME: u32 = 6;
/// `OpDecorate`.
const OP_DECORATE: u32 = 71;
/// `OpVariable`.
const OP_VARIABLE: u32 = 59;
/// `Location` decoration.
const DECORATION_LOCATION: u32 = 30;
/// The `Input` storage class.
const STORAGE_INPUT: u32 = 1;
/// The `Output` storage class.
const STORAGE_OUTPUT: u32 = 3;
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
    let mut struct_id = None;
    let mut names: HashMap<(u32, u32), String> = HashMap::new();
    let mut offsets: HashMap<(u32, u32), u32> = HashMap::new();
    for_each_instruction(spirv, |op, args| match op {
        OP_NAME if args.len() >= 2 && string(&args[1..]) == block => struct_id = Some(args[0]),
        OP_MEMBER_NAME if args.len() >= 3 => {
            names.insert((args[0], args[1]), string(&args[2..]));
        }
        OP_MEMBER_DECORATE if args.len() >= 4 && args[2] == DECORATION_OFFSET => {
            offsets.insert((args[0], args[1]), args[3]);
        }
        _ => {}
    })?;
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

/// The locations of the stage inputs a module declares (`layout(location = N) in`), in
/// ascending order; built-ins have no location and are left out. For a vertex shader these
/// are the attributes the pipeline's vertex input state must provide: no more (the
/// validation layer warns of attributes nothing reads), no fewer. `None` if the bytes are
/// not SPIR-V.
pub fn input_locations(spirv: &[u8]) -> Option<Vec<u32>> {
    locations(spirv, STORAGE_INPUT)
}

/// The locations of the stage outputs a module declares (`layout(location = N) out`), in
/// ascending order: what a vertex stage hands the fragment stage. `None` if not SPIR-V.
pub fn output_locations(spirv: &[u8]) -> Option<Vec<u32>> {
    locations(spirv, STORAGE_OUTPUT)
}

/// The locations of the variables of `storage` class.
fn locations(spirv: &[u8], storage: u32) -> Option<Vec<u32>> {
    let mut locations: HashMap<u32, u32> = HashMap::new();
    let mut variables = Vec::new();
    for_each_instruction(spirv, |op, args| match op {
        OP_DECORATE if args.len() >= 3 && args[1] == DECORATION_LOCATION => {
            locations.insert(args[0], args[2]);
        }
        OP_VARIABLE if args.len() >= 3 && args[2] == storage => variables.push(args[1]),
        _ => {}
    })?;
    let mut out: Vec<u32> = variables
        .iter()
        .filter_map(|id| locations.get(id).copied())
        .collect();
    out.sort_unstable();
    Some(out)
}

/// Calls `f(opcode, operands)` for each instruction after the header; `None` if the bytes
/// are not SPIR-V or an instruction runs past the end.
fn for_each_instruction(spirv: &[u8], mut f: impl FnMut(u32, &[u32])) -> Option<()> {
    let words = words(spirv)?;
    let mut i = 5; // after the header
    while i < words.len() {
        let count = (words[i] >> 16) as usize;
        if count == 0 || i + count > words.len() {
            return None;
        }
        f(words[i] & 0xffff, &words[i + 1..i + count]);
        i += count;
    }
    Some(())
}

/// The module's words, if it is SPIR-V (the magic number, a whole header).
fn words(spirv: &[u8]) -> Option<Vec<u32>> {
    if !spirv.len().is_multiple_of(4) || spirv.len() < 20 {
        return None;
    }
    let words: Vec<u32> = spirv
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    (words[0] == MAGIC).then_some(words)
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
