# remote/codecs: (owned by its issue; empty until written)
