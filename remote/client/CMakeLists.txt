# remote/client: (owned by its issue; empty until written)
