//! Stage 5 set-up of method `shape` (eq. 5.7): the role of every vertex in the garment-wide
//! harmonic system — interior vertices and (with [`FreeBoundary::Natural`]) unsewn boundary
//! vertices are unknowns; corners and seam vertices are fixed at their boundary positions, or
//! (with [`SeamMode::Transfer`]) each seam sample and its twin become one shared unknown, side b
//! seeing it through the inverse transfer.
//!
//! Unknowns are numbered piece by piece, vertex by vertex, then seam by seam, sample by sample.

use super::boundary_positions::BoundaryPositions;
use super::harmonic::Role;
use super::options::{FreeBoundary, SeamMode};
use super::transfer::Transfer;
use unseam_mesh::GarmentMesh;

/// Every vertex's role and natural-boundary flag, per piece, and the number of unknowns.
pub(crate) struct Roles {
    pub roles: Vec<Vec<Role>>,
    pub neumann: Vec<Vec<bool>>,
    pub n_unknowns: usize,
}

/// Assign every vertex its role.
pub(crate) fn assign_roles(
    mesh: &GarmentMesh,
    boundary: &BoundaryPositions,
    transfers: &[Transfer],
    free_boundary: FreeBoundary,
    seams: SeamMode,
) -> Roles {
    let mut n_unknowns = 0usize;
    let mut fresh = || {
        n_unknowns += 1;
        n_unknowns - 1
    };
    let mut roles: Vec<Vec<Role>> = Vec::with_capacity(mesh.pieces.len());
    let mut neumann: Vec<Vec<bool>> = Vec::with_capacity(mesh.pieces.len());
    for (p, pm) in mesh.pieces.iter().enumerate() {
        let (bnd, on_seam) = (&boundary.bnd[p], &boundary.on_seam[p]);
        let nb = pm.boundary.len();
        let mut r = Vec::with_capacity(pm.vertices.len());
        let mut nm = vec![false; pm.vertices.len()];
        for v in 0..pm.vertices.len() {
            if v >= nb {
                r.push(Role::Unknown { index: fresh(), map: Transfer::IDENTITY });
            } else if pm.boundary[v].s == 0.0 || on_seam[v] {
                r.push(Role::Fixed(bnd[v]));
            } else if free_boundary == FreeBoundary::Natural {
                r.push(Role::Unknown { index: fresh(), map: Transfer::IDENTITY });
                nm[v] = true;
            } else {
                r.push(Role::Fixed(bnd[v]));
            }
        }
        roles.push(r);
        neumann.push(nm);
    }
    if seams == SeamMode::Transfer {
        for (pairs, link) in boundary.twins.iter().zip(transfers) {
            let inv = link.inverse();
            let m = pairs.len() - 1;
            for &(pa, ia, pb, ib) in &pairs[1..m] {
                let index = fresh();
                roles[pa][ia] = Role::Unknown { index, map: Transfer::IDENTITY };
                roles[pb][ib] = Role::Unknown { index, map: inv };
            }
        }
    }
    Roles { roles, neumann, n_unknowns }
}
