//! A small document model, written as Markdown and as a self-contained HTML page with
//! the figures embedded: what the study's report ([`crate::report`]) and its sections
//! are made of.

use std::io;
use std::path::Path;

use base64::Engine as _;

pub enum Block {
    Heading(usize, String),
    Para(String),
    List(Vec<String>),
    Table(Vec<String>, Vec<Vec<String>>),
    /// Figure file (without extension), caption.
    Figure(String, String),
    Pre(String),
}

pub fn table(head: &[&str], rows: Vec<Vec<String>>) -> Block {
    Block::Table(head.iter().map(|h| h.to_string()).collect(), rows)
}

pub fn markdown(blocks: &[Block]) -> String {
    let mut md = String::new();
    let row = |cells: &[String]| {
        format!(
            "| {} |\n",
            cells
                .iter()
                .map(|c| c.replace('|', "\\|"))
                .collect::<Vec<_>>()
                .join(" | ")
        )
    };
    for b in blocks {
        match b {
            Block::Heading(level, t) => md += &format!("{} {t}\n\n", "#".repeat(*level)),
            Block::Para(t) => md += &format!("{t}\n\n"),
            Block::List(items) => {
                items.iter().for_each(|i| md += &format!("- {i}\n"));
                md += "\n";
            }
            Block::Table(head, rows) => {
                md += &row(head);
                md += &row(&vec!["---".to_string(); head.len()]);
                rows.iter().for_each(|r| md += &row(r));
                md += "\n";
            }
            Block::Figure(file, caption) => {
                md += &format!(
                "![{file}](figures/{file}.png)\n\n*{caption}* (also [SVG](figures/{file}.svg))\n\n"
            )
            }
            Block::Pre(t) => md += &format!("```\n{t}\n```\n\n"),
        }
    }
    md
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Escapes `s` and turns `**bold**` and `` `code` `` into HTML.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in escape(s).split("**").enumerate() {
        let code: String = part
            .split('`')
            .enumerate()
            .map(|(j, p)| {
                if j % 2 == 1 {
                    format!("<code>{p}</code>")
                } else {
                    p.to_string()
                }
            })
            .collect();
        out += &if i % 2 == 1 {
            format!("<strong>{code}</strong>")
        } else {
            code
        };
    }
    out
}

const CSS: &str = "\
body{font-family:sans-serif;max-width:1250px;margin:2em auto;padding:0 1em;line-height:1.45;\
color:#222}table{border-collapse:collapse;margin:1em 0;font-size:.9em}th,td{border:1px solid \
#bbb;padding:.25em .55em;text-align:left;vertical-align:top}th{background:#eee}\
tr:nth-child(even) td{background:#fafafa}figure{margin:1.5em 0}figure img{max-width:100%;\
border:1px solid #ddd}figcaption{font-style:italic;margin-top:.4em}code,pre{background:#f4f4f4}\
pre{padding:.8em;overflow-x:auto;font-size:.85em}h2{border-bottom:1px solid #ccc}";

pub fn html(title: &str, blocks: &[Block], figure_dir: &Path) -> io::Result<String> {
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n",
        escape(title)
    );
    let cells = |tag: &str, r: &[String]| {
        r.iter()
            .map(|c| format!("<{tag}>{}</{tag}>", inline(c)))
            .collect::<String>()
    };
    for b in blocks {
        match b {
            Block::Heading(level, t) => h += &format!("<h{level}>{}</h{level}>\n", inline(t)),
            Block::Para(t) => h += &format!("<p>{}</p>\n", inline(t)),
            Block::List(items) => {
                h += &format!(
                    "<ul>{}</ul>\n",
                    items
                        .iter()
                        .map(|i| format!("<li>{}</li>", inline(i)))
                        .collect::<String>()
                )
            }
            Block::Table(head, rows) => {
                h += &format!(
                    "<table><thead><tr>{}</tr></thead><tbody>",
                    cells("th", head)
                );
                rows.iter()
                    .for_each(|r| h += &format!("<tr>{}</tr>", cells("td", r)));
                h += "</tbody></table>\n";
            }
            Block::Figure(file, caption) => {
                let png = std::fs::read(figure_dir.join(format!("{file}.png")))?;
                let data = base64::engine::general_purpose::STANDARD.encode(png);
                h += &format!(
                    "<figure><img alt=\"{file}\" src=\"data:image/png;base64,{data}\">\
                     <figcaption>{}</figcaption></figure>\n",
                    inline(caption)
                );
            }
            Block::Pre(t) => h += &format!("<pre>{}</pre>\n", escape(t)),
        }
    }
    h += "</body>\n</html>\n";
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inline_markup_becomes_escaped_html() {
        assert_eq!(
            inline("**a** `b` <c>"),
            "<strong>a</strong> <code>b</code> &lt;c&gt;"
        );
    }
}
