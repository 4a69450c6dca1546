"""The TAEMS reader: a lark LALR(1) grammar (``taems.lark``, package data), a fast
custom lexer (:mod:`taems.grammar.lexer`), the builder that makes the model in the
same pass (:mod:`taems.grammar.builder`), and the entry points
(:mod:`taems.grammar.reader`: ``loads``, ``load``, ``parse``)."""
