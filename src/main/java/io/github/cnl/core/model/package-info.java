/**
 * Local models of context agents: {@link io.github.cnl.core.model.LocalModel}, one affine function
 * {@code f_k(P) = a_k,0 + sum a_k,i p_i} per output, implemented by
 * {@code AffineLocalModel} over one
 * {@link io.github.cnl.core.model.MillerLocalModel} per output, and their update with a weight by
 * Miller's incremental least squares (AS 274), docs/SPECIFICATION.md §7.
 *
 * <p><b>Not part of the stable API</b>: the types here are public only because the learner
 * ({@code io.github.cnl.core}) uses them across the package boundary; a user of cnl never needs them,
 * and they may change in any release (README, "Stable API").
 */
package io.github.cnl.core.model;
