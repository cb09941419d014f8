# remote/server: (owned by its issue; empty until written)
