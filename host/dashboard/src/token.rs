//! [`Token`]: the run's secret that deploy and retract need, compared in
//! constant time.

use rand::Rng as _;

/// A run's dashboard token: 128 random bits, as 32 hexadecimal digits.
#[derive(Clone)]
pub struct Token(String);

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(…)")
    }
}

impl Token {
    /// A fresh token from the operating system's random source.
    pub fn random() -> Token {
        let bytes: [u8; 16] = rand::rng().random();
        Token(bytes.iter().map(|b| format!("{b:02x}")).collect())
    }

    /// The token's text.
    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// Whether `candidate` is this token (in time independent of where they differ).
    pub fn matches(&self, candidate: &str) -> bool {
        let (a, b) = (self.0.as_bytes(), candidate.as_bytes());
        a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_token_matches_itself_only() {
        let token = Token::random();
        assert_eq!(token.as_str().len(), 32);
        assert!(token.matches(token.as_str()));
        assert!(!token.matches(""));
        assert!(!token.matches(&token.as_str()[..31]));
        let mut other = token.as_str().to_string();
        let last = if other.ends_with('0') { "1" } else { "0" };
        other.replace_range(31.., last);
        assert!(!token.matches(&other));
        assert_ne!(Token::random().as_str(), token.as_str());
    }
}
