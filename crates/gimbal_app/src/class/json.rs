//! The protocol's JSON: flat objects of strings, numbers, booleans and
//! nulls. Natively serde_json reads and writes them; in the browser the
//! page's own `JSON`, so that the web bundle carries no JSON parser (serde_json
//! and its derives cost the bundle 17 KB gzip).

/// A value of a flat object.
#[derive(Clone, Debug, PartialEq)]
pub enum Field {
    /// A string.
    Str(String),
    /// A number.
    Num(f64),
    /// `true` or `false`.
    Bool(bool),
    /// `null`, or a nested value (which the protocol never sends).
    Null,
}

impl From<&str> for Field {
    fn from(text: &str) -> Self {
        Self::Str(text.to_owned())
    }
}

impl From<u32> for Field {
    fn from(n: u32) -> Self {
        Self::Num(f64::from(n))
    }
}

impl From<bool> for Field {
    fn from(b: bool) -> Self {
        Self::Bool(b)
    }
}

impl<T: Into<Field>> From<Option<T>> for Field {
    fn from(value: Option<T>) -> Self {
        value.map_or(Self::Null, Into::into)
    }
}

/// A JSON object's members, as read.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Object(pub Vec<(String, Field)>);

impl Object {
    fn get(&self, key: &str) -> Option<&Field> {
        self.0.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }

    /// The string `key`, if it is one.
    #[must_use]
    pub fn str(&self, key: &str) -> Option<&str> {
        match self.get(key)? {
            Field::Str(s) => Some(s),
            _ => None,
        }
    }

    /// The string `key`; `Some(None)` when it is missing or `null`, `None`
    /// when it is something else.
    #[must_use]
    pub fn optional_str(&self, key: &str) -> Option<Option<&str>> {
        match self.get(key) {
            None | Some(Field::Null) => Some(None),
            Some(Field::Str(s)) => Some(Some(s)),
            Some(_) => None,
        }
    }

    /// The whole number `key` from 0 to 2³² − 1, if it is one.
    #[must_use]
    pub fn u32(&self, key: &str) -> Option<u32> {
        match self.get(key)? {
            Field::Num(n) if n.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(n) => {
                Some(*n as u32)
            }
            _ => None,
        }
    }

    /// The boolean `key`; `default` when it is missing.
    #[must_use]
    pub fn bool_or(&self, key: &str, default: bool) -> Option<bool> {
        match self.get(key) {
            None => Some(default),
            Some(Field::Bool(b)) => Some(*b),
            Some(_) => None,
        }
    }
}

/// `text` read as a JSON object; `None` if it is not one.
#[must_use]
pub fn parse(text: &str) -> Option<Object> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let map: serde_json::Map<String, serde_json::Value> = serde_json::from_str(text).ok()?;
        Some(Object(
            map.into_iter()
                .map(|(key, value)| {
                    let field = match value {
                        serde_json::Value::String(s) => Field::Str(s),
                        serde_json::Value::Number(n) => n.as_f64().map_or(Field::Null, Field::Num),
                        serde_json::Value::Bool(b) => Field::Bool(b),
                        _ => Field::Null,
                    };
                    (key, field)
                })
                .collect(),
        ))
    }
    #[cfg(target_arch = "wasm32")]
    {
        use wasm_bindgen::JsCast as _;
        let value = js_sys::JSON::parse(text).ok()?;
        if !value.is_object() || js_sys::Array::is_array(&value) {
            return None;
        }
        let object: js_sys::Object = value.dyn_into().ok()?;
        let members = js_sys::Object::entries(&object)
            .iter()
            .filter_map(|entry| {
                let pair: js_sys::Array = entry.dyn_into().ok()?;
                let (key, value) = (pair.get(0).as_string()?, pair.get(1));
                let field = if let Some(s) = value.as_string() {
                    Field::Str(s)
                } else if let Some(n) = value.as_f64() {
                    Field::Num(n)
                } else if let Some(b) = value.as_bool() {
                    Field::Bool(b)
                } else {
                    Field::Null
                };
                Some((key, field))
            })
            .collect();
        Some(Object(members))
    }
}

/// The JSON object of `members`, in their order.
#[must_use]
pub fn write(members: &[(&str, Field)]) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let mut map = serde_json::Map::new();
        for (key, field) in members {
            let value = match field {
                Field::Str(s) => serde_json::Value::String(s.clone()),
                Field::Num(n) => serde_json::Number::from_f64(*n)
                    .map_or(serde_json::Value::Null, serde_json::Value::Number),
                Field::Bool(b) => serde_json::Value::Bool(*b),
                Field::Null => serde_json::Value::Null,
            };
            map.insert((*key).to_owned(), value);
        }
        serde_json::Value::Object(map).to_string()
    }
    #[cfg(target_arch = "wasm32")]
    {
        use wasm_bindgen::JsValue;
        let object = js_sys::Object::new();
        for (key, field) in members {
            let value = match field {
                Field::Str(s) => JsValue::from_str(s),
                Field::Num(n) => JsValue::from_f64(*n),
                Field::Bool(b) => JsValue::from_bool(*b),
                Field::Null => JsValue::NULL,
            };
            let _ = js_sys::Reflect::set(&object, &JsValue::from_str(key), &value);
        }
        js_sys::JSON::stringify(&object)
            .ok()
            .and_then(|s| s.as_string())
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objects_read_back() {
        let text = write(&[
            ("s", "a \"quoted\" ü\n".into()),
            ("n", 4_294_967_295_u32.into()),
            ("b", true.into()),
            ("z", Option::<&str>::None.into()),
        ]);
        let object = parse(&text).expect("an object");
        assert_eq!(object.str("s"), Some("a \"quoted\" ü\n"));
        assert_eq!(object.u32("n"), Some(u32::MAX));
        assert_eq!(object.bool_or("b", false), Some(true));
        assert_eq!(object.optional_str("z"), Some(None));
        assert_eq!(object.optional_str("missing"), Some(None));
        assert_eq!(object.bool_or("missing", true), Some(true));
    }

    #[test]
    fn numbers_must_be_whole_and_in_range() {
        let object =
            parse(r#"{"a": -1, "b": 1.5, "c": 4294967296, "d": "7", "e": 7}"#).expect("an object");
        assert_eq!(object.u32("a"), None);
        assert_eq!(object.u32("b"), None);
        assert_eq!(object.u32("c"), None);
        assert_eq!(object.u32("d"), None);
        assert_eq!(object.u32("e"), Some(7));
    }

    #[test]
    fn only_objects_are_objects() {
        for bad in ["", "[]", "1", "\"x\"", "null", "{", "{\"a\":}"] {
            assert_eq!(parse(bad), None, "{bad}");
        }
        assert_eq!(
            parse(r#"{"a": {"b": 1}}"#).map(|o| o.0),
            Some(vec![("a".into(), Field::Null)])
        );
    }
}
