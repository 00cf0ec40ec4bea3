/**
 * Local models of context agents: the affine model {@code f(P) = a_0 + sum a_i p_i} and its update
 * with a weight by Miller's incremental least squares (AS 274), ALGORITHM.md §6.
 */
package io.github.cnl.core.model;
