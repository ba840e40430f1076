//! The key map: a pure function from a key press to a [`Message`], and the key list the help
//! overlay shows (kept beside the map so that the two cannot drift apart).

use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use super::app::Message;

/// The message for a key event, if the key means anything. Only presses count (Windows also
/// reports releases). With the help overlay open, only the keys that close it, and Ctrl-C, work.
pub fn message_for(key: KeyEvent, help_open: bool) -> Option<Message> {
    if key.kind != KeyEventKind::Press {
        return None;
    }
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
    if ctrl && matches!(key.code, KeyCode::Char('c') | KeyCode::Char('C')) {
        return Some(Message::Quit);
    }
    if help_open {
        return match key.code {
            KeyCode::Esc
            | KeyCode::Char('?')
            | KeyCode::Char('q')
            | KeyCode::Enter
            | KeyCode::F(1) => Some(Message::ToggleHelp),
            _ => None,
        };
    }
    let fine = |steps| {
        Some(Message::Adjust {
            steps,
            coarse: shift,
        })
    };
    let coarse = |steps| {
        Some(Message::Adjust {
            steps,
            coarse: true,
        })
    };
    match key.code {
        KeyCode::Up | KeyCode::Char('k') => Some(Message::SelectPrevious),
        KeyCode::Down | KeyCode::Char('j') => Some(Message::SelectNext),
        KeyCode::Left | KeyCode::Char('h') => fine(-1),
        KeyCode::Right | KeyCode::Char('l') => fine(1),
        KeyCode::Char('H') => coarse(-1),
        KeyCode::Char('L') => coarse(1),
        KeyCode::PageDown => coarse(-1),
        KeyCode::PageUp => coarse(1),
        KeyCode::Tab | KeyCode::BackTab | KeyCode::Char('t') => Some(Message::SwitchPanel),
        KeyCode::Char('[') => Some(Message::PreviousArm),
        KeyCode::Char(']') => Some(Message::NextArm),
        KeyCode::Char('p') => Some(Message::TogglePreset),
        KeyCode::Char('r') => Some(Message::ResetThrow),
        KeyCode::Char('R') => Some(Message::ResetTuning),
        KeyCode::Char('s') => Some(Message::Save),
        KeyCode::Char('?') | KeyCode::F(1) => Some(Message::ToggleHelp),
        KeyCode::Char('a') => Some(Message::ToggleAscii),
        KeyCode::Char('q') | KeyCode::Esc => Some(Message::Quit),
        _ => None,
    }
}

/// The keys, as the help overlay lists them: (keys, what they do). Each fits half the overlay.
pub const KEY_HELP: [(&str, &str); 13] = [
    ("↑ ↓  k j", "select a slider"),
    ("← →  h l", "small step down / up"),
    ("Shift+← →  H L", "big step down / up"),
    ("PgDn PgUp", "big step down / up"),
    ("Tab  t", "throw ↔ tuning"),
    ("[ ]", "previous / next arm"),
    ("r", "reset the throw"),
    ("R", "remove the tuning"),
    ("p", "preset coarse / fine"),
    ("s", "save to new files"),
    ("a", "ASCII plots on / off"),
    ("?  F1", "this help"),
    ("q  Esc  Ctrl-C", "quit"),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn press(code: KeyCode) -> KeyEvent {
        KeyEvent::new(code, KeyModifiers::NONE)
    }

    fn with(code: KeyCode, m: KeyModifiers) -> KeyEvent {
        KeyEvent::new(code, m)
    }

    #[test]
    fn arrows_and_vi_keys_select_and_adjust() {
        assert_eq!(
            message_for(press(KeyCode::Up), false),
            Some(Message::SelectPrevious)
        );
        assert_eq!(
            message_for(press(KeyCode::Char('k')), false),
            Some(Message::SelectPrevious)
        );
        assert_eq!(
            message_for(press(KeyCode::Down), false),
            Some(Message::SelectNext)
        );
        assert_eq!(
            message_for(press(KeyCode::Char('j')), false),
            Some(Message::SelectNext)
        );
        let fine = |steps| {
            Some(Message::Adjust {
                steps,
                coarse: false,
            })
        };
        let coarse = |steps| {
            Some(Message::Adjust {
                steps,
                coarse: true,
            })
        };
        assert_eq!(message_for(press(KeyCode::Left), false), fine(-1));
        assert_eq!(message_for(press(KeyCode::Char('h')), false), fine(-1));
        assert_eq!(message_for(press(KeyCode::Right), false), fine(1));
        assert_eq!(message_for(press(KeyCode::Char('l')), false), fine(1));
        assert_eq!(
            message_for(with(KeyCode::Left, KeyModifiers::SHIFT), false),
            coarse(-1)
        );
        assert_eq!(
            message_for(with(KeyCode::Right, KeyModifiers::SHIFT), false),
            coarse(1)
        );
        assert_eq!(
            message_for(with(KeyCode::Char('L'), KeyModifiers::SHIFT), false),
            coarse(1)
        );
        assert_eq!(
            message_for(with(KeyCode::Char('H'), KeyModifiers::SHIFT), false),
            coarse(-1)
        );
        assert_eq!(message_for(press(KeyCode::PageUp), false), coarse(1));
        assert_eq!(message_for(press(KeyCode::PageDown), false), coarse(-1));
    }

    #[test]
    fn commands() {
        let m = |c| message_for(press(KeyCode::Char(c)), false);
        assert_eq!(m('q'), Some(Message::Quit));
        assert_eq!(message_for(press(KeyCode::Esc), false), Some(Message::Quit));
        assert_eq!(m('r'), Some(Message::ResetThrow));
        assert_eq!(
            message_for(with(KeyCode::Char('R'), KeyModifiers::SHIFT), false),
            Some(Message::ResetTuning)
        );
        assert_eq!(m('p'), Some(Message::TogglePreset));
        assert_eq!(m('s'), Some(Message::Save));
        assert_eq!(m('?'), Some(Message::ToggleHelp));
        assert_eq!(m('a'), Some(Message::ToggleAscii));
        assert_eq!(m('['), Some(Message::PreviousArm));
        assert_eq!(m(']'), Some(Message::NextArm));
        assert_eq!(
            message_for(press(KeyCode::Tab), false),
            Some(Message::SwitchPanel)
        );
        assert_eq!(m('z'), None);
    }

    #[test]
    fn ctrl_c_quits_even_over_the_help() {
        let ctrl_c = with(KeyCode::Char('c'), KeyModifiers::CONTROL);
        assert_eq!(message_for(ctrl_c, false), Some(Message::Quit));
        assert_eq!(message_for(ctrl_c, true), Some(Message::Quit));
    }

    #[test]
    fn the_help_overlay_takes_only_its_closing_keys() {
        assert_eq!(
            message_for(press(KeyCode::Esc), true),
            Some(Message::ToggleHelp)
        );
        assert_eq!(
            message_for(press(KeyCode::Char('?')), true),
            Some(Message::ToggleHelp)
        );
        assert_eq!(
            message_for(press(KeyCode::Char('q')), true),
            Some(Message::ToggleHelp)
        );
        assert_eq!(message_for(press(KeyCode::Right), true), None);
    }

    #[test]
    fn releases_and_repeats_are_ignored() {
        let mut release = press(KeyCode::Right);
        release.kind = KeyEventKind::Release;
        assert_eq!(message_for(release, false), None);
        let mut repeat = press(KeyCode::Char('q'));
        repeat.kind = KeyEventKind::Repeat;
        assert_eq!(message_for(repeat, false), None);
    }
}
