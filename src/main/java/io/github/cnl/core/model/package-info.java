/**
 * Local models of context agents: {@link io.github.cnl.core.model.LocalModel}, one affine function
 * {@code f_k(P) = a_k,0 + sum a_k,i p_i} per output, implemented by
 * {@link io.github.cnl.core.model.AffineLocalModel} over one
 * {@link io.github.cnl.core.model.MillerLocalModel} per output, and their update with a weight by
 * Miller's incremental least squares (AS 274), docs/SPECIFICATION.md §7.
 */
package io.github.cnl.core.model;
