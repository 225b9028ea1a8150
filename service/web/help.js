// The form's help texts. They are the OpenAPI document's descriptions, which are
// CommonMark: inline code, emphasis, links, paragraphs and lists are shown formatted.

import {default as markdownit} from "./markdown-it.js";
import {el} from "./util.js";

// html: false shows a description's raw HTML as text, so no description can put markup
// on the page; markdown-it's link check drops javascript:, vbscript: and data: targets.
const markdown = markdownit("commonmark", {html: false});

// One paragraph (most descriptions) is shown inline, in a <small> that fits a label or a
// legend; more than one block (paragraphs, a list) in a <div> of its own.
export function helpNode(text, attrs = {}) {
  const tokens = markdown.parse(text, {});
  const inline = tokens.length === 3 && tokens[0].type === "paragraph_open";
  const node = el(inline ? "small" : "div", {...attrs, class: "help"});
  node.innerHTML = inline ? markdown.renderInline(text) : markdown.render(text);
  return node;
}
