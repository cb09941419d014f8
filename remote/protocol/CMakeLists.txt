# remote/protocol: (owned by its issue; empty until written)
