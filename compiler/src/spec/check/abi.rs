//! The checks of `abi: (...)`: every name one that naga's WGSL writer
//! keeps as written and that no other name of the shaders takes, every
//! number in WebGPU's guaranteed limits, every format wide enough, and no
//! two attributes at one location or two resources at one binding.
//!
//! Each error points at the choice that collides, the later one where
//! both were written, and names the other.

use super::{Checker, Kind};
use crate::abi::{
    self, Abi, AttributeKind, Form, IDENTIFIER_ALLOWED, Slot, TransformSource, identifier_problem,
};
use crate::spec::schema::Range as Allowed;
use crate::spec::{Scene, SpecError};

/// One resource the whole shaders would declare, with the paths of the
/// fields that place it.
struct Placed {
    what: String,
    slot: Slot,
    /// The field that holds its group, and the one that holds its binding.
    group_path: &'static str,
    binding_path: &'static str,
}

impl Checker<'_> {
    /// Every ABI check, in the order the module doc lists them.
    pub(super) fn abi(&self, scene: &Scene) -> Result<(), SpecError> {
        let abi = &scene.abi;
        self.abi_names(scene)?;
        self.abi_numbers(scene)?;
        self.abi_formats(abi)?;
        self.abi_locations(scene)?;
        self.abi_bindings(scene)
    }

    /// A name that naga keeps as written and that is not a WGSL keyword.
    fn name(&self, path: &str, name: &str) -> Result<(), SpecError> {
        let problem = identifier_problem(name).map(str::to_owned).or_else(|| {
            crate::lower::reserved_in_wgsl(name)
                .then(|| "it is a WGSL keyword or built-in name".to_owned())
        });
        match problem {
            Some(problem) => Err(self.error(
                Kind::InvalidName,
                path,
                path,
                format!("{path} is {name:?}, which cannot be a shader name: {problem}"),
                IDENTIFIER_ALLOWED,
            )),
            None => Ok(()),
        }
    }

    fn abi_names(&self, scene: &Scene) -> Result<(), SpecError> {
        let abi = &scene.abi;
        self.name("abi.prefix", &abi.prefix)?;
        self.name("abi.entry_points.vertex", &abi.vertex_entry)?;
        self.name("abi.entry_points.fragment", &abi.fragment_entry)?;
        if let Some(name) = &abi.uniforms.struct_name {
            self.name("abi.uniforms.struct_name", name)?;
        }
        let prefix = &abi.uniforms.member_prefix;
        if !prefix.is_empty() {
            let bad = !prefix.starts_with(|c: char| c.is_ascii_alphabetic())
                || !prefix
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_')
                || prefix.contains("__");
            if bad {
                return Err(self.error(
                    Kind::InvalidName,
                    "abi.uniforms.member_prefix",
                    "abi.uniforms.member_prefix",
                    format!(
                        "abi.uniforms.member_prefix is {prefix:?}, which cannot start a member's name"
                    ),
                    "ASCII letters, digits and `_`, starting with a letter, without `__`",
                ));
            }
            for name in member_names(scene) {
                self.name("abi.uniforms.member_prefix", &format!("{prefix}{name}"))?;
            }
        }
        if let TransformSource::User(user) = &abi.transforms {
            self.name("abi.transforms.struct_name", &user.struct_name)?;
            let paths = [
                "abi.transforms.model_view",
                "abi.transforms.projection",
                "abi.transforms.normal_matrix",
            ];
            let members = user.members();
            for (i, (path, name)) in paths.iter().zip(members).enumerate() {
                self.name(path, name)?;
                if let Some(j) = members[..i].iter().position(|other| *other == name) {
                    return Err(self.collision(
                        path,
                        format!("{path} is {name:?}, the name of {} too", paths[j]),
                        "a name of its own for each member",
                    ));
                }
            }
        }
        if let Some(path) = &abi.import_path {
            let bad = path
                .split("::")
                .find_map(|part| identifier_problem(part).map(|p| (part, p)));
            if let Some((part, problem)) = bad {
                return Err(self.error(
                    Kind::InvalidName,
                    "abi.import_path",
                    "abi.import_path",
                    format!(
                        "abi.import_path is {path:?}, whose part {part:?} is not a name: {problem}"
                    ),
                    "names joined by `::`, such as \"lighting::scene\"",
                ));
            }
        }
        self.abi_name_collisions(scene)
    }

    /// No two module-scope names of either form alike.
    fn abi_name_collisions(&self, scene: &Scene) -> Result<(), SpecError> {
        let abi = &scene.abi;
        for form in [Form::Whole, Form::Module] {
            let names = scope_names(abi, scene, form);
            for (i, later) in names.iter().enumerate() {
                let Some(earlier) = names[..i].iter().find(|n| n.1 == later.1) else {
                    continue;
                };
                // Point at a name the spec wrote: the later one's, else the earlier's.
                let written = |n: &(Option<&'static str>, String, String)| {
                    n.0.filter(|path| self.is_written(path))
                };
                let (this, other) = match (written(later), written(earlier)) {
                    (Some(_), _) | (None, None) => (later, earlier),
                    (None, Some(_)) => (earlier, later),
                };
                let path = this.0.unwrap_or("abi");
                let in_form = match form {
                    Form::Whole => "the whole shaders",
                    Form::Module => "the module form",
                };
                return Err(self.collision(
                    path,
                    format!(
                        "{} is named {:?} in {in_form}, as {} is",
                        this.2, this.1, other.2
                    ),
                    "a name no other entry point, struct or global of the shaders has",
                ));
            }
        }
        Ok(())
    }

    fn abi_numbers(&self, scene: &Scene) -> Result<(), SpecError> {
        let abi = &scene.abi;
        for kind in AttributeKind::ALL {
            let path = format!("abi.attributes.{}.location", kind.name());
            let location = abi.attributes.get(kind).location;
            self.number(&path, f64::from(location), Allowed::Location)?;
        }
        let slots = [
            (
                "abi.uniforms.group",
                abi.uniforms.slot.group,
                Allowed::Group,
            ),
            (
                "abi.uniforms.binding",
                abi.uniforms.slot.binding,
                Allowed::Binding,
            ),
            ("abi.textures.group", abi.textures.group, Allowed::Group),
            (
                "abi.textures.sampler",
                abi.textures.sampler,
                Allowed::Binding,
            ),
            (
                "abi.textures.first_binding",
                abi.textures.first,
                Allowed::Binding,
            ),
        ];
        for (path, value, allowed) in slots {
            self.number(path, f64::from(value), allowed)?;
        }
        if let Some(user) = abi.user_transforms() {
            self.number(
                "abi.transforms.group",
                f64::from(user.slot.group),
                Allowed::Group,
            )?;
            self.number(
                "abi.transforms.binding",
                f64::from(user.slot.binding),
                Allowed::Binding,
            )?;
        }
        // The maps from first_binding, and each further sampler after them
        // (`abi::texture_layout`): the last of them must be in range too.
        let layout = crate::lighting::scene_texture_layout(scene);
        let last = layout
            .textures
            .iter()
            .map(|t| t.binding)
            .chain(layout.samplers.iter().skip(1).map(|s| s.binding))
            .max();
        if let Some(last) = last.filter(|&b| b > abi::MAX_BINDING) {
            let path = "abi.textures.first_binding";
            let maps = layout.textures.len() as u32;
            let extra = layout.samplers.len() as u32 - 1;
            return Err(self.error(
                Kind::OutOfRange,
                path,
                path,
                format!(
                    "{path} is {}, so the last of the scene's {maps} maps and {extra} further samplers would be at binding {last}, out of range",
                    abi.textures.first,
                ),
                format!(
                    "at most {} for {maps} maps and {extra} further samplers (bindings go to {})",
                    (abi::MAX_BINDING + 1).saturating_sub(maps + extra),
                    abi::MAX_BINDING
                ),
            ));
        }
        Ok(())
    }

    fn abi_formats(&self, abi: &Abi) -> Result<(), SpecError> {
        for kind in AttributeKind::ALL {
            let format = abi.attributes.get(kind).format;
            if format.components() < kind.components() {
                let path = format!("abi.attributes.{}.format", kind.name());
                let allowed: Vec<&str> = kind.formats().map(|f| f.name()).collect();
                return Err(self.error(
                    Kind::WrongFormat,
                    &path,
                    &path,
                    format!(
                        "{path} is {}, {} components, but the {} has {}",
                        format.name(),
                        format.components(),
                        kind.name(),
                        kind.components()
                    ),
                    format!(
                        "a format of at least {} components: {}",
                        kind.components(),
                        allowed.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }

    /// No two attributes the vertex stage declares at one location.
    fn abi_locations(&self, scene: &Scene) -> Result<(), SpecError> {
        let mut declared = vec![AttributeKind::Position, AttributeKind::Normal];
        if scene.textures.uses_texcoord() {
            declared.push(AttributeKind::TexCoord);
        }
        if scene.textures.uses_tangent() {
            declared.push(AttributeKind::Tangent);
        }
        for (i, &kind) in declared.iter().enumerate() {
            let location = scene.abi.attributes.get(kind).location;
            let Some(&other) = declared[..i]
                .iter()
                .find(|&&k| scene.abi.attributes.get(k).location == location)
            else {
                continue;
            };
            let path_of = |k: AttributeKind| format!("abi.attributes.{}.location", k.name());
            let (path, other_path) = self.later(&path_of(kind), &path_of(other));
            return Err(self.collision(
                &path,
                format!(
                    "{path} is {location}, the location of {other_path} too: two attributes at one location"
                ),
                "a location no other attribute of the scene takes",
            ));
        }
        Ok(())
    }

    /// No two resources the shaders declare at one group and binding.
    fn abi_bindings(&self, scene: &Scene) -> Result<(), SpecError> {
        let placed = placed(scene);
        for (i, later) in placed.iter().enumerate() {
            let Some(earlier) = placed[..i].iter().find(|p| p.slot == later.slot) else {
                continue;
            };
            // Point at a field the spec wrote: the later resource's, else the earlier's.
            let (at, other) = match self.written_of(later) {
                Some(path) => (path, earlier),
                None => match self.written_of(earlier) {
                    Some(path) => (path, later),
                    None => (later.binding_path, earlier),
                },
            };
            let this = if std::ptr::eq(other, earlier) {
                later
            } else {
                earlier
            };
            return Err(self.collision(
                at,
                format!(
                    "{} is at {}, where {} is too: two resources at one binding",
                    this.what, this.slot, other.what
                ),
                "a group and binding no other resource of the shaders takes",
            ));
        }
        Ok(())
    }

    /// The field placing `resource` that the spec wrote: its binding's, else its group's.
    fn written_of(&self, resource: &Placed) -> Option<&'static str> {
        [resource.binding_path, resource.group_path]
            .into_iter()
            .find(|path| self.is_written(path))
    }

    fn is_written(&self, path: &str) -> bool {
        self.source
            .is_some_and(|source| source.locations.span_of(path).is_some())
    }

    /// Of two paths, the one to point at: `b` unless only `a` was
    /// written; and the other one.
    fn later(&self, b: &str, a: &str) -> (String, String) {
        if self.is_written(b) || !self.is_written(a) {
            (b.to_owned(), a.to_owned())
        } else {
            (a.to_owned(), b.to_owned())
        }
    }

    fn collision(&self, path: &str, message: String, allowed: &str) -> SpecError {
        self.error(Kind::AbiCollision, path, path, message, allowed)
    }
}

/// The names of the uniform block's members before the prefix: the
/// transforms' and each parameter's.
fn member_names(scene: &Scene) -> Vec<String> {
    let mut names: Vec<String> = ["model_view", "projection", "normal_matrix"]
        .map(String::from)
        .to_vec();
    names.extend(scene.dynamic.iter().map(|p| p.ident()));
    names
}

/// Every module-scope name of one form, with the field that chose it (if
/// any) and what it names, in the order they are checked.
fn scope_names(
    abi: &Abi,
    scene: &Scene,
    form: Form,
) -> Vec<(Option<&'static str>, String, String)> {
    let struct_path = abi
        .uniforms
        .struct_name
        .as_ref()
        .map(|_| "abi.uniforms.struct_name");
    let mut names = Vec::new();
    let global = |name: &str| abi.global_name(form, name);
    match form {
        Form::Whole => {
            names.push((
                Some("abi.entry_points.vertex"),
                abi.vertex_entry.clone(),
                "the vertex entry point".to_owned(),
            ));
            names.push((
                Some("abi.entry_points.fragment"),
                abi.fragment_entry.clone(),
                "the fragment entry point".to_owned(),
            ));
            names.push((
                None,
                abi::VERTEX_OUTPUT.to_owned(),
                "the vertex output struct".to_owned(),
            ));
        }
        Form::Module => {
            for function in ["shade", "normal", "vertex", "fragment"] {
                names.push((
                    Some("abi.prefix"),
                    format!("{}_{function}", abi.prefix),
                    format!("the module's function `{}_{function}`", abi.prefix),
                ));
            }
            names.push((
                Some("abi.prefix"),
                global("Colors"),
                "the module's colours struct".to_owned(),
            ));
        }
    }
    names.push((
        struct_path,
        abi.uniform_struct(form),
        "the uniform struct".to_owned(),
    ));
    names.push((
        None,
        abi.uniforms_var(form),
        "the uniform block's global".to_owned(),
    ));
    if let (Form::Whole, Some(user)) = (form, abi.user_transforms()) {
        names.push((
            Some("abi.transforms.struct_name"),
            user.struct_name.clone(),
            "the transforms struct".to_owned(),
        ));
        names.push((
            None,
            abi::interface::USER_TRANSFORMS_VAR.to_owned(),
            "the transforms global".to_owned(),
        ));
    }
    if scene.textures.any() {
        names.push((None, global(abi::SAMPLER_VAR), "the sampler".to_owned()));
        for map in [
            abi::DIFFUSE_MAP,
            abi::SPECULAR_MAP,
            abi::NORMAL_MAP,
            abi::BUMP_MAP,
            abi::ENVIRONMENT_MAP,
        ] {
            names.push((None, global(map), format!("the map `{map}`")));
            let sampler = format!("{map}{}", abi::SAMPLER_SUFFIX);
            names.push((None, global(&sampler), format!("the sampler `{sampler}`")));
        }
    }
    names
}

/// The resources of the whole shaders, in the order they are checked:
/// the uniform block, the transforms, the first sampler, the maps, the
/// further samplers.
fn placed(scene: &Scene) -> Vec<Placed> {
    let abi = &scene.abi;
    let mut placed = Vec::new();
    if abi.transforms_in_block() || !scene.dynamic.is_empty() {
        placed.push(Placed {
            what: "the uniform block (abi.uniforms)".into(),
            slot: abi.uniforms.slot,
            group_path: "abi.uniforms.group",
            binding_path: "abi.uniforms.binding",
        });
    }
    if let Some(user) = abi.user_transforms() {
        placed.push(Placed {
            what: "the transforms struct (abi.transforms)".into(),
            slot: user.slot,
            group_path: "abi.transforms.group",
            binding_path: "abi.transforms.binding",
        });
    }
    if scene.textures.any() {
        let layout = crate::lighting::scene_texture_layout(scene);
        let group = abi.textures.group;
        placed.push(Placed {
            what: "the sampler (abi.textures.sampler)".into(),
            slot: abi.textures.sampler_slot(),
            group_path: "abi.textures.group",
            binding_path: "abi.textures.sampler",
        });
        for (index, texture) in layout.textures.iter().enumerate() {
            placed.push(Placed {
                what: format!(
                    "the map `{}` (abi.textures.first_binding + {index})",
                    texture.name
                ),
                slot: Slot {
                    group,
                    binding: texture.binding,
                },
                group_path: "abi.textures.group",
                binding_path: "abi.textures.first_binding",
            });
        }
        // Each further sampler (a map sampled another way than the first),
        // after the maps.
        for sampler in layout.samplers.iter().skip(1) {
            placed.push(Placed {
                what: format!(
                    "the sampler `{}` (after the maps from abi.textures.first_binding)",
                    sampler.name
                ),
                slot: Slot {
                    group,
                    binding: sampler.binding,
                },
                group_path: "abi.textures.group",
                binding_path: "abi.textures.first_binding",
            });
        }
    }
    placed
}
