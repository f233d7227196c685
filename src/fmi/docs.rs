//! Documentation generated from the variable table: a Markdown table and documentation/index.html.
